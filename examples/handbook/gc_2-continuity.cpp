// gc_2-continuity: a transition curve of degree four with common osculating circles at both
// joints. c and d are continued beyond their ends by splitting them at ±2 and again at 1/2;
// the first three points of each continuation fix tangent and curvature, and the middle point
// may slide parallel to the tangents (handbook 2.6, Example 2.34, Figures 2.54, 2.55).
#include "opengeom.h"

BezierCurve2d FirstCurve, SecondCurve, TransitionCurve;
BezierCurve2d first_curve, second_curve;  // the continuations beyond the joints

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
  int n2 = SecondCurve.GetPNum( );
  first_curve.Def( Green, 200, n1, P );
  second_curve.Def( Blue, 200, n2, Q );
  // The osculating circle at the start of a degree-m curve is (m - 1)/m |ΔB0 × ΔB1| / |ΔB0|³:
  // the continuations must have the transition's degree four, so they are elevated to five
  // points (the OCR-damaged listing reads "if ( n1 <= 2 ) ... ElevateDegree( 3 - n1 )").
  if ( n1 < 5 )
    first_curve.ElevateDegree( 5 - n1 );
  if ( n2 < 5 )
    second_curve.ElevateDegree( 5 - n2 );
  first_curve.Split( 2.0 );
  second_curve.Split( -2.0 );
  first_curve.Split( 0.5, true );
  second_curve.Split( 0.5 );
  first_curve.ReversePolygon( );

  P2d R[5];
  R[0] = first_curve.GetControlPoint( 0 );
  R[1] = first_curve.GetControlPoint( 1 );
  R[3] = second_curve.GetControlPoint( 1 );
  R[4] = second_curve.GetControlPoint( 0 );
  P2d A, B;
  A = first_curve.GetControlPoint( 2 );
  B = second_curve.GetControlPoint( 2 );
  StrL2d s1, s2;
  s1.Def( A, V2d( R[0], R[1] ) );
  s2.Def( B, V2d( R[3], R[4] ) );
  R[2] = s1 * s2;
  TransitionCurve.Def( Red, 200, 5, R );
}

void Scene::Draw( )
{
  // the continuations near the joints only: beyond, the cubics run far out of the picture
  BezierCurve2d near_first = first_curve, near_second = second_curve;
  near_first.Split( 0.35 );
  near_second.Split( 0.35 );
  near_first.Draw( THIN );
  near_second.Draw( THIN );
  FirstCurve.DrawControlPolygon( Green, THIN );
  SecondCurve.DrawControlPolygon( Blue, THIN );
  TransitionCurve.DrawControlPolygon( Red, THIN );
  FirstCurve.Draw( THICK );
  SecondCurve.Draw( THICK );
  TransitionCurve.Draw( THICK );
  FirstCurve.MarkControlPoints( Green, 0.15, 0.1 );
  SecondCurve.MarkControlPoints( Blue, 0.15, 0.1 );
  TransitionCurve.MarkControlPoints( Red, 0.2, 0.12 );
  // The common osculating circles at the joints.
  Circ2d k1 = TransitionCurve.OsculatingCircle( Orange, 0 );
  Circ2d k2 = TransitionCurve.OsculatingCircle( Orange, 1 );
  k1.Draw( THIN );
  k2.Draw( THIN );
  PrintString( Red, -11, 9.5, "s: GC2 transition" );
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
    xyCoordinates( -12.0, 12.0, -6.0, 10.5 );
}
