// bezier_curve: a Bézier curve of degree three with its control polygon, and the algorithm of
// de Casteljau for a parameter u running through [0, 1] (handbook 2.6, Figures 2.47, 2.48).
#include "opengeom.h"

BezierCurve2d BezierCurve;
PulsingReal U;

void Scene::Init( )
{
  P2d P[4];
  P[0]( -10, -7 );
  P[1]( -8, 4 );
  P[2]( 5, 7 );
  P[3]( 10, -7 );
  BezierCurve.Def( Black, 200, 4, P );
  U.Def( 0.5, 0.005, 0, 1, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  BezierCurve.Draw( VERY_THICK );
  BezierCurve.DrawControlPolygon( Blue, THICK );
  BezierCurve.MarkControlPoints( Blue, 0.15, 0.1 );
  // The de Casteljau points B_ij of Figure 2.48: every level divides the edges of the one
  // before in the ratio u : ( 1 - u ); the last point lies on the curve, the last edge touches it.
  BezierCurve.DrawDeCasteljau( U, Green, THIN, 0.12 );
  P2d C = BezierCurve.CurvePoint( U );
  C.Mark( Red, 0.25, 0.15 );
  PrintString( Black, -11, 9, "u = %.3f", (Real) U );
}

void Scene::Animate( )
{
  U.Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12.0, 12.0, -9.0, 10.0 );
}
