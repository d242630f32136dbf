// c_n-continuity: transition curves of continuity GC^n (here even C^n) for n = 1 … 4 between
// two Bézier curves: the continuations of c and d beyond their joints, elevated to degree
// 2n + 1, each give n + 1 points of the transition (handbook 2.6, Example 2.34; printed there
// as "c.n-continuity.cpp"). Not the lowest degree possible, as the handbook remarks.
#include "opengeom.h"

BezierCurve2d FirstCurve, SecondCurve, TransitionCurve;
int Continuity;

// The curve c continued beyond its end point (second == false) or d beyond its start point,
// of the given degree, starting at the joint.
BezierCurve2d Continuation( BezierCurve2d &c, bool at_start, int degree )
{
  BezierCurve2d e = c;
  if ( e.GetPNum( ) < degree + 1 )
    e.ElevateDegree( degree + 1 - e.GetPNum( ) );
  if ( !at_start )
  {
    e.Split( 2.0 );
    e.Split( 0.5, true );
    e.ReverseOrder( );
  }
  else
  {
    e.Split( -2.0 );
    e.Split( 0.5 );
  }
  return e;
}

void DefTransition( int n )
{
  int degree = 2 * n + 1;
  if ( FirstCurve.GetPNum( ) - 1 > degree )
    degree = FirstCurve.GetPNum( ) - 1;
  if ( SecondCurve.GetPNum( ) - 1 > degree )
    degree = SecondCurve.GetPNum( ) - 1;
  BezierCurve2d e = Continuation( FirstCurve, false, degree );
  BezierCurve2d f = Continuation( SecondCurve, true, degree );
  P2d R[20];
  // The first n + 1 points of each continuation; any points between them keep the continuity.
  for ( int i = 0; i <= degree; i++ )
    R[i] = i <= degree / 2 ? e.GetControlPoint( i ) : f.GetControlPoint( degree - i );
  TransitionCurve.Def( Red, 200, degree + 1, R );
}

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
  Continuity = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  int n = 1 + ( ( FrameNum( ) - 1 ) / 60 ) % 4;  // a new n every 60 frames
  if ( n != Continuity )
  {
    Continuity = n;
    DefTransition( n );
  }
  FirstCurve.DrawControlPolygon( Green, THIN );
  SecondCurve.DrawControlPolygon( Blue, THIN );
  TransitionCurve.DrawControlPolygon( Red, THIN );
  FirstCurve.Draw( THICK );
  SecondCurve.Draw( THICK );
  TransitionCurve.Draw( THICK );
  FirstCurve.MarkControlPoints( Green, 0.15, 0.1 );
  SecondCurve.MarkControlPoints( Blue, 0.15, 0.1 );
  TransitionCurve.MarkControlPoints( Red, 0.2, 0.12 );
  PrintString( Red, -11, 9.5, "GC%d transition of degree %d", n, TransitionCurve.GetPNum( ) - 1 );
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
