// nurbs2d: rational B-splines (NURBS2d). The weight of one control point swings between 0.1 and 8:
// the curve is pulled toward it or pushed away (thin curves: weights 0.1, 1/2, 1, 2, 8; a weight
// 0 would make the point a direction, a point at infinity, and send the curve out of the
// picture). Below,
// the exact circle of nine weighted control points (weights 1 and √2/2, quadratic) —
// handbook 2.6, "nurbs2d.cpp"; lecture, slide 35.
#include "opengeom.h"

const int PNum = 7;
NURBS2d Curve, Family[5], Circle;
PulsingReal Weight;
const Real FamilyWeight[5] = { 0.1, 0.5, 1, 2, 8 };
P2d P[PNum];
Real W[PNum];

void Scene::Init( )
{
  P[0]( -11, 1 );
  P[1]( -9, 8 );
  P[2]( -4, 3 );
  P[3]( 0, 9 );
  P[4]( 4, 3 );
  P[5]( 9, 8 );
  P[6]( 11, 1 );
  for ( int i = 0; i < PNum; i++ )
    W[i] = 1;
  for ( int j = 0; j < 5; j++ )
  {
    W[3] = FamilyWeight[j];
    Family[j].Def( LightGray, 200, PNum, P, W, 2 );
  }
  W[3] = 1;
  Curve.Def( Red, 200, PNum, P, W, 2 );
  Weight.Def( 1, 0.04, 0.1, 8, HARMONIC );

  const Real s = sqrt( 0.5 ), r = 3.5;
  P2d C[9] = { P2d( r, 0 ), P2d( r, r ), P2d( 0, r ), P2d( -r, r ), P2d( -r, 0 ), P2d( -r, -r ), P2d( 0, -r ),
               P2d( r, -r ), P2d( r, 0 ) };
  for ( int i = 0; i < 9; i++ )
    C[i] += V2d( 0, -5.5 );
  Real w[9] = { 1, s, 1, s, 1, s, 1, s, 1 };
  Real t[12] = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
  Circle.Def( Blue, 200, 12, t, 9, C, w );
  AllowRestart( );
}

void Scene::Draw( )
{
  for ( int j = 0; j < 5; j++ )
    Family[j].Draw( THIN );
  Curve.DrawControlPolygon( Gray, THIN );
  Curve.MarkControlPoints( Gray, 0.15, 0.1 );
  Curve.GetControlPoint( 3 ).Mark( Red, 0.3, 0.2 );
  Curve.Draw( THICK );
  PrintString( Red, -11, 10.3, "NURBS of order 4, weight of the red point: %.2f", (Real) Weight );

  Circle.DrawControlPolygon( Gray, THIN );
  Circle.MarkControlPoints( Gray, 0.15, 0.1 );
  Circle.Draw( THICK );
  PrintString( Blue, 4.5, -9.5, "a circle: 9 points, order 3" );
}

void Scene::Animate( )
{
  Weight.Next( );
  Curve.SetWeight( 3, Weight );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12.0, 12.0, -10.0, 11.0 );
}
