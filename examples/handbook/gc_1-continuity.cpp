// gc_1-continuity: the transition curve s of degree two between two Bézier curves c and d with
// common tangents at both joints: S0 = C_n, S1 = [C_n, C_n-1] ∩ [D0, D1], S2 = D0
// (handbook 2.6, Example 2.34, Figure 2.53).
#include "opengeom.h"

BezierCurve2d FirstCurve, SecondCurve, TransitionCurve;

void Scene::Init( )
{
  P2d P[4];
  P[0]( -11, -4 );
  P[1]( -9, 3 );
  P[2]( -6, -2 );
  P[3]( -3, 0 );
  FirstCurve.Def( Green, 200, 4, P );
  P2d Q[4];
  Q[0]( 4, 1 );
  Q[1]( 7, -1 );
  Q[2]( 9, 5 );
  Q[3]( 11, -3 );
  SecondCurve.Def( Blue, 200, 4, Q );

  int n1 = FirstCurve.GetPNum( );
  StrL2d s1, s2;
  s1.Def( FirstCurve.GetControlPoint( n1 - 1 ), FirstCurve.GetControlPoint( n1 - 2 ) );
  s2.Def( SecondCurve.GetControlPoint( 0 ), SecondCurve.GetControlPoint( 1 ) );
  P2d S[3];
  S[0] = FirstCurve.GetControlPoint( n1 - 1 );
  S[1] = s1 * s2;
  S[2] = SecondCurve.GetControlPoint( 0 );
  TransitionCurve.Def( Red, 200, 3, S );
}

void Scene::Draw( )
{
  FirstCurve.DrawControlPolygon( Green, THIN );
  SecondCurve.DrawControlPolygon( Blue, THIN );
  TransitionCurve.DrawControlPolygon( Red, THIN );
  FirstCurve.Draw( THICK );
  SecondCurve.Draw( THICK );
  TransitionCurve.Draw( THICK );
  FirstCurve.MarkControlPoints( Green, 0.15, 0.1 );
  SecondCurve.MarkControlPoints( Blue, 0.15, 0.1 );
  TransitionCurve.MarkControlPoints( Red, 0.2, 0.12 );
  PrintString( Green, -11, 6, "c" );
  PrintString( Blue, 10, 5.5, "d" );
  PrintString( Red, 0, 6.5, "s: GC1 transition" );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12.0, 12.0, -6.0, 8.0 );
}
