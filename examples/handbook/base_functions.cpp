// base_functions: the B-spline base functions N_i^k of orders k = 1 … 7 over the knot vector
// T = (t0, …, t7), by the recursion (10) of the handbook (handbook 2.6, Example 2.38, Figure 2.59).
#include "opengeom.h"

const int M = 8;
const Real T[M] = { -4, -2.5, -1, 0.2, 1.1, 2, 2.9, 4 };
const int K = 8;  // maximal order of the B-spline base functions (plus one)
const Color Col[10] = { Brown, Red, Yellow, Green, Blue, Orange, Cyan, Pink, Magenta, LightYellow };
const Real ScaleX = 3, ScaleY = 8;

Real SplineN( Real t, int i, int k )
{
  if ( k == 1 )
    return ( ( t <= T[i] ) || ( T[i + 1] < t ) ) ? 0 : 1;
  else
    return ( t - T[i] ) / ( T[i + k - 1] - T[i] ) * SplineN( t, i, k - 1 ) +
           ( T[i + k] - t ) / ( T[i + k] - T[i + 1] ) * SplineN( t, i + 1, k - 1 );
}

class BSplineBase: public ParamCurve2d
{
public:
  void Def( Color c, int PointNum, int i, int k )
  {
    I = i, K = k;
    // The supporting interval [t_I, t_I+K] (the OCR-damaged listing reads min( 0, T[I] )).
    ParamCurve2d::Def( c, PointNum, T[I], T[I + K] );
  }
  virtual P2d CurvePoint( Real u )
  {
    return P2d( ScaleX * u, ScaleY * SplineN( u, I, K ) );
  }
  void Draw( ThinOrThick style, Real max_dist = -1 )
  {
    if ( I > 0 )
      StraightLine2d( col, P2d( ScaleX * T[0], 0 ), P2d( ScaleX * T[I], 0 ), style );
    if ( I + K < M - 1 )
      StraightLine2d( col, P2d( ScaleX * T[I + K], 0 ), P2d( ScaleX * T[M - 1], 0 ), style );
    if ( K == 1 && I < M - 1 )
    {
      StraightLine2d( col, P2d( ScaleX * T[I], 0 ), P2d( ScaleX * T[I], ScaleY ), style );
      StraightLine2d( col, P2d( ScaleX * T[I], ScaleY ), P2d( ScaleX * T[I + 1], ScaleY ), style );
      StraightLine2d( col, P2d( ScaleX * T[I + 1], ScaleY ), P2d( ScaleX * T[I + 1], 0 ), style );
    }
    else if ( K == 2 && I < M - 2 )
    {
      StraightLine2d( col, P2d( ScaleX * T[I], 0 ), P2d( ScaleX * T[I + 1], ScaleY ), style );
      StraightLine2d( col, P2d( ScaleX * T[I + 1], ScaleY ), P2d( ScaleX * T[I + 2], 0 ), style );
    }
    else
      ParamCurve2d::Draw( style, max_dist );
  }
  void SetCol( Color c ) { col = c; }

private:
  int I, K;
  Color col;
};

BSplineBase BaseF[M][K];

void Scene::Init( )
{
  int i, k;
  for ( k = 1; k < K; k++ )
    for ( i = 0; i < M - k; i++ )
    {
      BaseF[i][k].Def( Col[k], 61, i, k );
      BaseF[i][k].SetCol( Col[k] );
    }
}

void Scene::Draw( )
{
  int i, k;
  for ( k = 1; k < K; k++ )
    for ( i = 0; i < M - k; i++ )
      BaseF[i][k].Draw( MEDIUM );
  // The knots on the x-axis and the unit on the y-axis.
  StraightLine2d( Black, P2d( ScaleX * T[0] - 1, 0 ), P2d( ScaleX * T[M - 1] + 1, 0 ), THIN );
  StraightLine2d( Black, P2d( 0, -0.5 ), P2d( 0, ScaleY + 1 ), THIN );
  StraightLine2d( Black, P2d( -0.3, ScaleY ), P2d( 0.3, ScaleY ), THIN );
  PrintString( Black, 0.4, ScaleY - 0.2, "1" );
  for ( i = 0; i < M; i++ )
  {
    P2d( ScaleX * T[i], 0 ).Mark( Black, 0.12 );
    PrintString( Black, ScaleX * T[i] - 0.3, -1.0, "t%d", i );
  }
  // the legend in one row above the graphs, where no graph passes
  for ( k = 1; k < K; k++ )
    PrintString( Col[k], -12 + 3.4 * ( k - 1 ), ScaleY + 1.3, "k = %d", k );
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
    xyCoordinates( -14.0, 14.0, -2.0, 10.0 );
}
