// helicoid_catenoid: the helicoid bent into the catenoid without stretching. Every surface of the
// family cos θ · helicoid + sin θ · catenoid has the same first fundamental form (the parameter
// lines keep their lengths and angles) and is minimal (mean curvature 0); θ runs from 0° to 90°
// and back.
#include "opengeom.h"

HelicoidCatenoid Surf;
PulsingReal Theta;

void Scene::Init( )
{
  Theta.Def( 0, 0.75, 0, 90, HARMONIC );
  Surf.Def( Yellow, 2.2, 1.6, Theta( ), 72, 24 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.WireFrame( DarkGray, THIN, 4 );
  Surf.Contour( Black, MEDIUM );
  // one parameter line of each family, whose lengths the bending keeps
  Surf.ULine( Red, 1.0, THICK );
  Surf.VLine( Blue, 0.8, THICK );
}

void Scene::Animate( )
{
  Theta.Next( );
  Surf.SetAngle( Theta( ) );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 24, 18, 12 );
    ParallelLight( 1, 2, 3 );
  }
}
