// bezier_approx: a Bézier curve approximating an equiangular spiral by a Monte Carlo search:
// a random move of an inner control point is kept only when the score (the integral of the
// distance between B(u) and T(u)) gets smaller. Keys: d / f double / halve the random step,
// s elevates the degree (handbook 2.6, Example 2.37, Figure 2.58). The step is taken in
// Animate so that drawing a frame twice does not change the search. Until a key is pressed the
// scene follows the handbook's recommended strategy by itself: it halves the step after 40
// failures in a row and elevates the degree every 400 frames (up to degree 8).
#include "opengeom.h"

class MyCurve: public ParamCurve2d
{
public:
  P2d CurvePoint( Real u )
  {
    Real u0 = -2, u1 = 5;
    u = ( 1 - u ) * u0 + u * u1;
    Real r = exp( 0.3 * u );
    return P2d( r * cos( u ), r * sin( u ) );
  }
};
MyCurve TargetCurve;
BezierCurve2d TestCurve;
RandNum Testx, Testy;
int N, N2, N3, Index;
Real VectorLength, Score, Score_old, MaxError;
Boolean ElevateDeg, Automatic;
int Failures;

Real DistError( ParamCurve2d *target, BezierCurve2d *test, Real u )
{
  return target->CurvePoint( u ).Distance( test->CurvePoint( u ) );
}

Real CalcScore( ParamCurve2d *target, BezierCurve2d *test, int n )
{
  if ( n % 2 )
    n++;
  Real area = DistError( target, test, 0 ) + DistError( target, test, 1 );
  Real dt = (Real) 1 / n;
  Real t = dt;
  int i, m = 4;
  for ( i = 1; i < n; i++ )
  {
    area += m * DistError( target, test, t );
    m = 6 - m;
    t += dt;
  }
  return area * dt / 3;
}

void Scene::Init( )
{
  TargetCurve.Def( Green, 200, 0, 1 );
  RandNum rndx, rndy;
  rndx.Def( -4, 4 );
  rndy.Def( -4, 4 );
  P2d T[3];
  T[0] = TargetCurve.CurvePoint( 0 );
  T[1].Def( rndx( ), rndy( ) );
  T[2] = TargetCurve.CurvePoint( 1 );
  TestCurve.Def( Red, 200, 3, T );
  Testx.Def( -1, 1 );
  Testy.Def( -1, 1 );
  N = 3;
  N2 = 2 * N - 4;
  N3 = N - 3;
  Index = 1;
  VectorLength = 0.5;
  ElevateDeg = false;
  Automatic = true;
  Failures = 0;
  Score_old = CalcScore( &TargetCurve, &TestCurve, 100 );
  AllowRestart( );
}

void Scene::Draw( )
{
  // The target and the test curve are what the picture is about (the test curve converges to
  // the target, Figure 2.58); the inner control points the search moves lie off the curve, the
  // farther the higher the degree, and may leave the picture.
  Essential( true );
  TargetCurve.Draw( THICK );
  Essential( false );
  TestCurve.DrawControlPolygon( Gray, THIN );
  TestCurve.MarkControlPoints( Gray, 0.08, 0.05 );
  Essential( true );
  TestCurve.Draw( MEDIUM );
  Essential( false );
  MaxError = 0;
  for ( int i = 0; i <= 300; i++ )
    MaxError = fmax( MaxError, DistError( &TargetCurve, &TestCurve, i / 300.0 ) );
  PrintString( Black, -5.5, 5.2, "frame number = %d", FrameNum( ) );
  PrintString( Black, -5.5, 4.6, "score = %f", Score_old );
  PrintString( Black, -5.5, 4.0, "max. error = %f", MaxError );
  PrintString( Black, -5.5, 3.4, "degree %d, vector length %.4f", N - 1, VectorLength );
  PrintString( Black, -5.5, -5.0, "keys: d / f double / halve the step, s elevates the degree" );
}

void Scene::Animate( )
{
  int key = TheKeyPressed( );
  switch ( key )
  {
  case 'd':
    VectorLength *= 2;
    break;
  case 'f':
    VectorLength *= 0.5;
    break;
  case 's':
    ElevateDeg = true;
    break;
  }
  if ( key != 0 )
    Automatic = false;
  if ( Automatic && FrameNum( ) % 400 == 0 && N < 9 )
  {
    ElevateDeg = true;
    VectorLength = 0.5;
  }
  if ( ElevateDeg )
  {
    TestCurve.ElevateDegree( 1 );
    N++;
    N2 = 2 * N - 4;
    N3 = N - 3;
    ElevateDeg = false;
  }
  // The inner points in the order 1, 2, …, N - 2, N - 2, …, 2, 1, …
  Index = FrameNum( ) % ( N2 );
  if ( Index > N3 )
    Index = N2 - Index;
  else
    Index++;

  P2d P_old = TestCurve.GetControlPoint( Index );
  V2d v( Testx( ), Testy( ) );
  v.Normalize( );
  v *= VectorLength;
  TestCurve.SetControlPoint( Index, P_old + v );
  Score = CalcScore( &TargetCurve, &TestCurve, 100 );
  if ( Score_old < Score )
  {
    TestCurve.SetControlPoint( Index, P_old );
    if ( Automatic && ++Failures == 40 )
    {
      VectorLength = fmax( 0.5 * VectorLength, 1e-3 );
      Failures = 0;
    }
  }
  else
  {
    Score_old = Score;
    Failures = 0;
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -6.0, 6.0, -5.5, 5.5 );
}
