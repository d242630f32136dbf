// rat_bezier_curve: an integral and a rational Bézier curve with the same control polygon
// (handbook 2.6, Figure 2.51), and rational quadratics as conics: middle weight w < 1 an
// ellipse, w = 1 a parabola, w > 1 a hyperbola (lecture, slide 35). The weight of the middle
// point of the upper curve swings between 0 and 6.
#include "opengeom.h"

BezierCurve2d IntegralCurve;
RatBezierCurve2d RationalCurve;
RatBezierCurve2d Conic[3];
PulsingReal Weight;
const Real ConicWeight[3] = { 0.5, 1, 2 };
const Color ConicColor[3] = { Blue, Green, Red };

void Scene::Init( )
{
  P2d P[5];
  P[0]( -11, 1 );
  P[1]( -8, 9 );
  P[2]( 0, 4 );
  P[3]( 8, 9 );
  P[4]( 11, 1 );
  IntegralCurve.Def( Black, 200, 5, P );
  Real w[5] = { 1, 3, 1, 3, 1 };
  RationalCurve.Def( Red, 200, 5, P, w );
  Weight.Def( 3, 0.05, 0, 6, HARMONIC );

  P2d Q[3];
  Q[0]( -8, -9 );
  Q[1]( 0, -1 );
  Q[2]( 8, -9 );
  for ( int i = 0; i < 3; i++ )
  {
    Real v[3] = { 1, ConicWeight[i], 1 };
    Conic[i].Def( ConicColor[i], 200, 3, Q, v );
  }
  AllowRestart( );
}

void Scene::Draw( )
{
  IntegralCurve.DrawControlPolygon( Gray, THIN );
  IntegralCurve.MarkControlPoints( Gray, 0.15, 0.1 );
  IntegralCurve.Draw( THICK );
  RationalCurve.Draw( THICK );
  PrintString( Red, -11, 10.5, "weights 1, %.2f, 1, %.2f, 1", (Real) Weight, (Real) Weight );

  Conic[0].DrawControlPolygon( Gray, THIN );
  Conic[0].MarkControlPoints( Gray, 0.15, 0.1 );
  for ( int i = 0; i < 3; i++ )
  {
    Conic[i].Draw( THICK );
    PrintString( ConicColor[i], 4.5, -2.5 - 0.9 * i, "w = %.1f: %s", ConicWeight[i],
                 i == 0 ? "ellipse" : i == 1 ? "parabola" : "hyperbola" );
  }
}

void Scene::Animate( )
{
  Weight.Next( );
  RationalCurve.SetWeight( 1, Weight );
  RationalCurve.SetWeight( 3, Weight );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12.0, 12.0, -10.0, 11.5 );
}
