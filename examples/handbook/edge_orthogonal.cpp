// edge_orthogonal: two Bézier curves b and e whose connecting lines B(u)E(u) are normals of b
// (an edge-orthogonal patch): the exact solution by formula (8) and a test curve t improved by
// a Monte Carlo search that only accepts a random move of a control point when the score
// (the integral of the angle error) gets smaller; keys d / f double / halve the random step
// (handbook 2.6, Example 2.36, Figures 2.56, 2.57). The random step is taken in Animate so that
// drawing a frame twice does not change the search.
#include "opengeom.h"

const int N = 5, N1 = N - 1, N2 = 2 * N - 2;
BezierCurve2d BaseCurve, TestCurve, ExactSolution;
RandNum Testx, Testy;
int Index;
Real VectorLength, Score, Score_old;
const Real ErrorFactor = 0.05;

// The angle (radians) between the normal of c at u and the line from c(u) to d(u). The
// handbook's V2d::Angle( v, false, true ) becomes atan2 of cross and dot product.
Real Angle( BezierCurve2d *c, BezierCurve2d *d, Real u )
{
  V2d n = c->NormalVector( u );
  V2d w( c->CurvePoint( u ), d->CurvePoint( u ) );
  return atan2( n.x * w.y - n.y * w.x, n * w );
}

// Simpson's rule for the integral of |angle| over [0, 1] with n intervals.
Real CalcScore( BezierCurve2d *c, BezierCurve2d *d, int n )
{
  if ( n % 2 )
    n++;
  Real area = fabs( Angle( c, d, 0 ) ) + fabs( Angle( c, d, 1 ) );
  Real dt = (Real) 1 / n;
  Real t = dt;
  int i, m = 4;
  for ( i = 1; i < n; i++ )
  {
    area += m * fabs( Angle( c, d, t ) );
    m = 6 - m;
    t += dt;
  }
  return area * dt / 3;
}

Real GetAlpha( BezierCurve2d *c, BezierCurve2d *d )
{
  int m = c->GetPNum( );
  m--;
  int n = d->GetPNum( );
  return c->GetControlPoint( m ).Distance( d->GetControlPoint( n - 1 ) ) /
         c->GetControlPoint( m ).Distance( c->GetControlPoint( m - 1 ) );
}

Real GetBeta( BezierCurve2d *c, BezierCurve2d *d )
{
  return c->GetControlPoint( 0 ).Distance( d->GetControlPoint( 0 ) ) /
         c->GetControlPoint( 0 ).Distance( c->GetControlPoint( 1 ) );
}

// Formula (8): e_i = b_i + α i/N1 D Δ_{i-1} + β (N1 - i)/N1 D Δ_i, D the rotation through 90°;
// the end points are those of the test curve.
void EdgeOrthogonalPatch( Real alpha, Real beta, BezierCurve2d *base, BezierCurve2d *test, BezierCurve2d *exact )
{
  P2d B[N], E[N];
  int i;
  for ( i = 0; i < N; i++ )
    B[i] = base->GetControlPoint( i );
  for ( i = 1; i < N1; i++ )
  {
    V2d v = alpha * i / N1 * ( B[i] - B[i - 1] ) + beta * ( N1 - i ) / N1 * ( B[i + 1] - B[i] );
    v = V2d( -v.y, v.x );
    E[i] = B[i] + v;
  }
  E[0] = test->GetControlPoint( 0 );
  E[N1] = test->GetControlPoint( N1 );
  exact->Def( Blue, 200, N, E );
}

void Scene::Init( )
{
  P2d B[N];
  B[0]( -10, -6 );
  B[1]( -7, -7.5 );
  B[2]( -4, -8 );
  B[3]( 0, -8 );
  B[4]( 2, -6 );
  BaseCurve.Def( Green, 200, N, B );
  Testx.Def( -1, 1 );
  Testy.Def( -1, 1 );
  RandNum rndx, rndy;
  rndx.Def( -9, 1 );
  rndy.Def( -3, 1 );
  P2d T[N];
  int i;
  for ( i = 1; i < N1; i++ )
    T[i].Def( rndx( ), rndy( ) );
  T[0] = B[0] + 3 * fabs( Testx( ) ) * BaseCurve.NormalVector( 0 );
  T[N - 1] = B[N - 1] + 3 * fabs( Testx( ) ) * BaseCurve.NormalVector( 1 );
  TestCurve.Def( Red, 200, N, T );
  EdgeOrthogonalPatch( GetAlpha( &BaseCurve, &TestCurve ), GetBeta( &BaseCurve, &TestCurve ), &BaseCurve,
                       &TestCurve, &ExactSolution );
  Index = 1;
  VectorLength = 0.5;
  Score_old = CalcScore( &BaseCurve, &TestCurve, 100 );
  Score = Score_old;
  AllowRestart( );
}

void Scene::Draw( )
{
  // The patch: connecting lines of corresponding points.
  for ( int j = 0; j <= 20; j++ )
    StraightLine2d( LightGray, BaseCurve.CurvePoint( j / 20.0 ), TestCurve.CurvePoint( j / 20.0 ), THIN );
  ExactSolution.Draw( MEDIUM );
  BaseCurve.Draw( THICK );
  TestCurve.Draw( THICK );
  BaseCurve.DrawControlPolygon( Green, THIN );
  TestCurve.DrawControlPolygon( Red, THIN );
  BaseCurve.MarkControlPoints( Green, 0.15, 0.1 );
  TestCurve.MarkControlPoints( Red, 0.15, 0.1 );

  // The angle function (black) and a distance curve to b proportional to the error (yellow).
  const int number_of_points = 300;
  Real u, delta = (Real) 1 / ( number_of_points - 1 ), max_deviation = 0, deg = 0;
  int i;
  for ( i = 0, u = 0; i < number_of_points; i++, u += delta )
  {
    deg = Angle( &BaseCurve, &TestCurve, u );
    max_deviation = fmax( max_deviation, fabs( Deg( deg ) ) );
    P2d F( 4 * u + 7, deg + 6 );
    F.Mark( Black, 0.04 );
    P2d E = BaseCurve.CurvePoint( u ) + Deg( deg ) * ErrorFactor * BaseCurve.NormalVector( u );
    E.Mark( Yellow, 0.04 );
  }
  StraightLine2d( Black, P2d( 7, 6 ), P2d( 11, 6 ), THIN );
  // (from x = 1.5: at 4 : 3 the longest line reaches x = 10, the picture ends at 13.2)
  PrintString( Black, 1.5, 3.5, "Score = %2.6f", Score_old );
  PrintString( Black, 1.5, 2.7, "max. dev. = %.2f deg", max_deviation );
  PrintString( Black, 1.5, 1.9, "vector length = %.4f (keys d, f)", VectorLength );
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
  }
  if ( ( FrameNum( ) ) % ( N2 ) < N1 )
    Index += 1;
  else
    Index -= 1;

  P2d P_old = TestCurve.GetControlPoint( Index ), P;
  if ( !( Index == 0 ) && !( Index == N1 ) )
  {
    V2d v( Testx( ), Testy( ) );
    v.Normalize( );
    v *= VectorLength;
    P = P_old + v;
  }
  else
  {
    // The end points stay on the normals of b at its ends.
    V2d v = BaseCurve.NormalVector( Index == 0 ? 0 : 1 );
    v *= Testx( );
    v *= VectorLength;
    P = P_old + v;
  }
  TestCurve.SetControlPoint( Index, P );
  Score = CalcScore( &BaseCurve, &TestCurve, 100 );
  if ( Score_old < Score )
    TestCurve.SetControlPoint( Index, P_old );
  else
  {
    Score_old = Score;
    if ( ( Index == 0 ) || ( Index == N1 ) )
      EdgeOrthogonalPatch( GetAlpha( &BaseCurve, &TestCurve ), GetBeta( &BaseCurve, &TestCurve ), &BaseCurve,
                           &TestCurve, &ExactSolution );
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12.0, 12.0, -10.0, 8.0 );
}
