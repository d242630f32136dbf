// regulus: two projective point rows on skew lines l1 and l2 — three pairs of corresponding
// points (red, orange, magenta) fix the projectivity — join corresponding points by the lines of
// a regulus, one family of generators of a hyperboloid of one sheet. The quadric's polarity: a
// point P, its polar plane, and the tangents from P that touch the quadric along the polar plane
// (handbook 5.2, projective geometry in space).
#include "opengeom.h"

ProjScale3d Row1, Row2;
Projectivity3d Proj;
Regulus R;
QuadricPolarity Q;
Real Phi;

void Scene::Init( )
{
  Row1.Def( P3d( -6, -3, -4 ), P3d( 0, -3, -4 ), P3d( 6, -3, -4 ) );
  Row2.Def( P3d( 3, -9, 4 ), P3d( 3, 0, 4 ), P3d( 3, 6, 4 ) );
  Proj.Def( Row1, Row2 );
  R.Def( LightYellow, Proj, 40, 10, -11, 11, -0.4, 1.4 );
  Q = R.Quadric( );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  R.Shade( SMOOTH, REFLECTING );
  R.DrawGenerators( DarkGray, 40, THIN );
  Row1.GetLine( ).Draw( Blue, -13, 13, THICK );
  Row2.GetLine( ).Draw( Blue, -15, 15, THICK );
  const Color pair[3] = { Red, Orange, Magenta };
  for ( int i = 1; i <= 3; i++ )
  {
    P3d X = Row1.GetPoint( i ), Y = Proj.MapPoint( X );
    StraightLine3d( pair[ i - 1 ], X, Y, THICK, 0.02 );
    X.Mark( pair[ i - 1 ], 0.3, 0.15 );
    Y.Mark( pair[ i - 1 ], 0.3, 0.15 );
  }
  // polarity: the point P, and where the generators meet its polar plane (the contact conic)
  P3d P( 14 * cos( Arc( Phi ) ), 14 * sin( Arc( Phi ) ), 2 + 3 * sin( Arc( 2 * Phi ) ) );
  Plane polar = Q.PolarPlane( P );
  for ( int i = 0; i <= 60; i++ )
  {
    StrL3d g = R.Generator( -11 + 22.0 * i / 60 );
    std::optional<P3d> T = polar.Intersection( g );
    if ( T && T->Distance( Origin ) < 30 )
    {
      StraightLine3d( Green, P, *T, THIN, 0.02 );
      T->Mark( DarkGreen, 0.12 );
    }
  }
  P.Mark( DarkGreen, 0.35, 0.18 );
}

void Scene::Animate( )
{
  Phi += 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 50, 30, 25 );
    ParallelLight( 1, 2, 3 );
  }
}
