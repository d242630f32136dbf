// steinmetz_solid: three cylinders of equal radius about the x-, y- and z-axes intersected — the
// Steinmetz solid, bounded by twelve pieces of cylinders that meet in the arcs of eight ellipses
// (handbook chapter 4). The cylinders are prisms of 64 sides; the camera circles the solid.
#include "opengeom.h"

RegPrism Cylinder[ 3 ];
Solid Steinmetz;
const Real R = 3;

void Scene::Init( )
{
  const StrL3d axis[ 3 ] = { StrL3d( P3d( -5, 0, 0 ), Xdir ), StrL3d( P3d( 0, -5, 0 ), Ydir ),
                             StrL3d( P3d( 0, 0, -5 ), Zdir ) };
  for ( int i = 0; i < 3; i++ )
    Cylinder[ i ].Def( Yellow, R, 10, 64, SOLID, axis[ i ] );
  Solid x, y, z;
  x.Def( Cylinder[ 0 ] );
  y.Def( Cylinder[ 1 ] );
  z.Def( Cylinder[ 2 ] );
  Steinmetz = x * y * z;
  Steinmetz.SetCreaseAngle( 20 );  // the prisms' faces meet at 5.6°: smooth; the ellipses are sharp
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 18, 12, 10 );
    ZoomIn( 1.6 );
    ParallelLight( 2, 1, 3 );
  }
  else
    RotateHorizontally( 2 );
}

void Scene::Draw( )
{
  Steinmetz.ShadeWithContour( Black, MEDIUM, SMOOTH, REFLECTING );
  // The three axes, thin, through the solid.
  StraightLine3d( Red, P3d( -6, 0, 0 ), P3d( 6, 0, 0 ), THIN );
  StraightLine3d( Green, P3d( 0, -6, 0 ), P3d( 0, 6, 0 ), THIN );
  StraightLine3d( Blue, P3d( 0, 0, -6 ), P3d( 0, 0, 6 ), THIN );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
