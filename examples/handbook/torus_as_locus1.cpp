// torus_as_locus1: the points seeing a segment AB under a constant angle form a torus — its
// meridian circles and one parallel circle (handbook 1.4, Figure 1.7). C runs on the torus: it
// turns on its meridian circle and the meridian about AB, so the torus stays the same.
#include "opengeom.h"

P3d A, B, C, M;
Circ3d CircumCircle, Meridian;  // the meridian circle through C

void Scene::Init( )
{
  A( -4, 3, -3 );
  B( 4, 0, 3 );
  C( 3, 0, 5 );
  CircumCircle.Def( Black, A, B, C, 100 );
  M = CircumCircle.GetCenter( );
  Meridian.Def( Red, A, C, B, 50 );
  AllowRestart( );
}

void Scene::Draw( )
{
  StrL3d rot_axis;
  rot_axis.Def( A, B );
  Circ3d meridian_circle = Meridian;
  int i, n = 30;
  for ( i = 0; i < n; i++ )
  {
    meridian_circle.Draw( THIN );
    meridian_circle.Rotate( rot_axis, 360.0 / n );
  }
  Circ3d parallel_circle;
  parallel_circle.Def( Black, C, rot_axis, 70 );
  parallel_circle.Draw( MEDIUM );

  StraightLine3d( Black, A, B, VERY_THICK );
  StraightLine3d( Green, A, C, MEDIUM );
  StraightLine3d( Green, B, C, MEDIUM );
  Real gamma = fabs( MarkAngle( Blue, A, C, B, 1, 20, THIN ) );
  PrintString( Blue, -3, 8, "$gamma$=%.3f", gamma );
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  C.Mark( Green, 0.2, 0.1 );
}

void Scene::Animate( )
{
  StrL3d axis;
  axis.Def( A, B );
  // on the meridian circle through C, then with that circle about AB: C runs on the torus (the
  // handbook turns C about the first circle's axis, which leaves the torus once the circle has
  // turned about AB)
  C.Rotate( CircumCircle.GetAxis( ), 2 );
  CircumCircle.Rotate( axis, 2 );
  Meridian.Rotate( axis, 2 );
  C.Rotate( axis, 2 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 28, 18, 12 );
  }
}
