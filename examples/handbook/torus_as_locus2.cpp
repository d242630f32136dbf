// torus_as_locus2: the torus of points seeing AB under a constant angle, shaded as a surface of
// revolution of a meridian arc (handbook 1.4, Figure 1.8). The meridian is the arc A C B of the
// circumcircle (the points that see AB under the angle at C), turned about AB through 245° so that
// the open side faces the camera: the triangle ABC lies inside, in the meridian plane of C, and C
// runs to and fro on the edge of the surface (on the other arc of the circle, inside the surface,
// it would be hidden).
#include "opengeom.h"

P3d A, B, C, M;
Circ3d CircumCircle;
PulsingReal Phi;  // where C is on the circumcircle: degrees from A, B at 137°, C at first at 160°
SurfOfRevol Torus;

void Scene::Init( )
{
  A( -4, 3, -3 );
  B( 4, 0, 3 );
  C( 3, 0, 5 );
  CircumCircle.Def( Black, A, B, C, 100 );
  M = CircumCircle.GetCenter( );
  Phi.Def( 160, 2, 142, 354, LINEAR );  // on the arc B C A, the one that sees AB under the angle at C
  Circ3d meridian_circle;
  meridian_circle.Def( Red, A, C, B, 60 );
  CubicSpline3d m;
  meridian_circle.Copy( m, 2, 38 );  // from A (point 1) to just before B (at 223°, point 38.2)
  Torus.Def( Yellow, false, 60, m, 5, 250, StrL3d( A, B ) );
  AllowRestart( );
}

void Scene::Draw( )
{
  Torus.Shade( SMOOTH, REFLECTING );
  Torus.GetAxis( ).Draw( Black, -3, A.Distance( B ) + 3, MEDIUM );
  StraightLine3d( Green, A, C, MEDIUM, 0.05 );
  StraightLine3d( Green, B, C, MEDIUM, 0.05 );
  CircumCircle.Draw( THIN );
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  C.Mark( Green, 0.2, 0.1 );
}

void Scene::Animate( )
{
  C = CircumCircle.PointOnCircle( Phi.Next( ) );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 28, 18, 12 );
  }
}
