// blending_function: the lecture's example of a spline function g(t) of three quadratic pieces
// a(t) = t²/2, b(t) = 3/4 − (t − 3/2)², c(t) = (3 − t)²/2 with support [0, 3]; the pieces meet
// at the joints t = 1, 2 with equal values 1/2 and slopes ±1 (lecture, slides 33, 34). g is
// the quadratic B-spline basis function over the knots 0, 1, 2, 3: its NUBS value (dots)
// lies on the curve.
#include "opengeom.h"

const Real Scale = 6;  // the graph is drawn six times enlarged

Real A( Real t ) { return 0.5 * t * t; }
Real B( Real t ) { return 0.75 - ( t - 1.5 ) * ( t - 1.5 ); }
Real C( Real t ) { return 0.5 * ( 3 - t ) * ( 3 - t ); }

NUBS2d Spline;  // quadratic, with the domain [0, 3]; its basis function N_2 is g

void DrawPiece( Real ( *f )( Real ), Real t0, Real t1, const Color &col )
{
  const int n = 60;
  for ( int i = 0; i < n; i++ )
  {
    Real s = t0 + ( t1 - t0 ) * i / n, e = t0 + ( t1 - t0 ) * ( i + 1 ) / n;
    StraightLine2d( col, P2d( Scale * s, Scale * f( s ) ), P2d( Scale * e, Scale * f( e ) ), VERY_THICK );
  }
}

void Scene::Init( )
{
  Real knots[8] = { -2, -1, 0, 1, 2, 3, 4, 5 };
  P2d P[5] = { P2d( 0, 0 ), P2d( 1, 0 ), P2d( 2, 0 ), P2d( 3, 0 ), P2d( 4, 0 ) };
  Spline.Def( Black, 50, 8, knots, 5, P );
}

void Scene::Draw( )
{
  ShowAxes2d( Gray, -1, 20, -1, 6 );
  // The pieces outside their spans, thin: each is a parabola, only its span belongs to g.
  DrawPiece( A, -0.3, 1.6, LightGray );
  DrawPiece( B, 0.4, 2.6, LightGray );
  DrawPiece( C, 1.4, 3.3, LightGray );
  DrawPiece( A, 0, 1, Red );
  DrawPiece( B, 1, 2, Green );
  DrawPiece( C, 2, 3, Blue );
  for ( int i = 0; i <= 30; i++ )
  {
    Real t = 3.0 * i / 30;
    // N_2 over the knots t_2 … t_5 = 0, 1, 2, 3.
    P2d( Scale * t, Scale * Spline.BaseFunction( 2, t ) ).Mark( Black, 0.08 );
  }
  P2d( Scale * 1, Scale * 0.5 ).Mark( Black, 0.2, 0.12 );
  P2d( Scale * 2, Scale * 0.5 ).Mark( Black, 0.2, 0.12 );
  PrintString( Red, 1.5, 5.5, "a(t) = t^2 / 2" );
  PrintString( Green, 6.3, 5.5, "b(t) = 3/4 - (t - 3/2)^2" );
  PrintString( Blue, 13.5, 5.5, "c(t) = (3 - t)^2 / 2" );
  PrintString( Black, 0.5, -1.2, "joints t = 1, 2: a(1) = b(1) = 1/2, a'(1) = b'(1) = 1, b'(2) = c'(2) = -1" );
  for ( int t = 0; t <= 3; t++ )
    PrintString( Black, Scale * t - 0.2, -0.6, "%d", t );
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
    xyCoordinates( -2.0, 21.0, -2.5, 7.0 );
}
