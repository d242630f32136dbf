// nurbs3d: a rational B-spline in space (NURBS3d) of order 4 whose control polygon is refined
// by knot insertion (Boehm's algorithm) every 20 frames: the polygon approaches the curve, the
// curve stays the same (handbook 2.6, "nurbs3d.cpp").
#include "opengeom.h"

const int PNum = 7;
NURBS3d Curve;
int Insertions;

void DefCurve( )
{
  P3d P[PNum];
  Real W[PNum] = { 1, 1.5, 0.7, 1, 0.7, 1.5, 1 };
  for ( int i = 0; i < PNum; i++ )
  {
    Real t = 1.5 * PI * i / ( PNum - 1 );
    P[i]( 9 * cos( t ), 9 * sin( t ), 1.5 * i - 5 + ( i % 2 ? 4 : -4 ) );
  }
  Curve.Def( Red, 300, PNum, P, W, 2 );
  Insertions = 0;
}

void Scene::Init( )
{
  DefCurve( );
  AllowRestart( );
}

void Scene::Draw( )
{
  Curve.DrawControlPolygon( Blue, THIN );
  Curve.MarkControlPoints( Blue, 0.2 );
  Curve.Draw( THICK );
  ShowAxes3d( Gray, 11, 11, 10 );
}

void Scene::Animate( )
{
  if ( FrameNum( ) % 20 == 0 )
  {
    if ( Insertions == 12 )
      DefCurve( );
    else
    {
      // The middle of the longest span.
      int best = 0;
      for ( int i = 0; i + 1 < Curve.GetKnotNum( ); i++ )
        if ( Curve.GetKnot( i + 1 ) - Curve.GetKnot( i ) > Curve.GetKnot( best + 1 ) - Curve.GetKnot( best ) )
          best = i;
      Curve.InsertKnot( 0.5 * ( Curve.GetKnot( best ) + Curve.GetKnot( best + 1 ) ) );
      Insertions++;
    }
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 45, 30, 25 );
}
