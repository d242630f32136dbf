// helix: a 3D curve in parametric form, P(t) = (cos t, sin t, b t), with its axis
// (lecture 3.5.3, "3D curves — the helix").
#include "opengeom.h"

const Real R = 5, B = 0.6;  // radius and rise per radian
Real Phase;

P3d Helix( Real t )
{
  return P3d( R * cos( t + Phase ), R * sin( t + Phase ), B * t - 9 );
}

void Scene::Init( )
{
  Phase = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  const int n = 600;
  const Real t_max = 30.0 / B;
  for ( int i = 0; i < n; i++ )
    StraightLine3d( Red, Helix( t_max * i / n ), Helix( t_max * ( i + 1 ) / n ), THICK );
  StraightLine3d( Black, P3d( 0, 0, -11 ), P3d( 0, 0, 23 ), MEDIUM );
  Helix( 0 ).Mark( Blue, 0.3 );
  ShowAxes3d( Gray, 8, 8, 4 );
}

void Scene::Animate( )
{
  Phase += 0.05;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // the helix rises from z = −9 to 21, its axis from −11 to 23: aimed at the middle
    DefaultCamera( 72, 45, 42 );
    ChangeTarget( 0, 0, 6 );
  }
}
