// nubs3d: B-spline curves in space (NUBS3d): an open curve of class C2 with its control
// polygon, a closed one of class C3, and the interpolating spline of class C2 through the
// points of a trefoil (chord-length parameters) — handbook 2.6, "nubs3d.cpp".
#include "opengeom.h"

NUBS3d OpenCurve, ClosedCurve, Interpolating;
const int PNum = 8, QNum = 12;
P3d Q[QNum];

void Scene::Init( )
{
  P3d P[PNum];
  for ( int i = 0; i < PNum; i++ )
  {
    Real t = 2 * PI * i / PNum;
    P[i]( 8 * cos( t ), 8 * sin( t ), ( i % 2 ? 5 : -1 ) );
  }
  OpenCurve.Def( Red, 200, PNum, P, 2 );
  for ( int i = 0; i < PNum; i++ )
    P[i].z -= 9;
  ClosedCurve.Def( Blue, 200, PNum, P, 3, true );
  for ( int i = 0; i < QNum; i++ )
  {
    Real t = 2 * PI * i / ( QNum - 1 );
    Q[i]( 3 * ( sin( t ) + 2 * sin( 2 * t ) ), 3 * ( cos( t ) - 2 * cos( 2 * t ) ), 10 - 3 * sin( 3 * t ) );
  }
  Interpolating.DefInterpolating( DarkGreen, 300, QNum, Q, 2 );
}

void Scene::Draw( )
{
  OpenCurve.DrawControlPolygon( Gray, THIN );
  OpenCurve.MarkControlPoints( Red, 0.25 );
  OpenCurve.Draw( THICK );
  ClosedCurve.DrawControlPolygon( Gray, THIN );
  ClosedCurve.MarkControlPoints( Blue, 0.25 );
  ClosedCurve.Draw( THICK );
  Interpolating.Draw( THICK );
  for ( int i = 0; i < QNum; i++ )
    Q[i].Mark( Black, 0.3 );
  ShowAxes3d( Gray, 12, 12, 14 );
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
    DefaultCamera( 50, 30, 25 );
}
