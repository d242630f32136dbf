// nubs2d: B-spline curves (NUBS2d) of one control polygon with the handbook's second defining
// method: open (top row) and closed (bottom row), continuity class 0, 1, 2 and 5. Class 0 is
// the control polygon itself, class 1 touches its sides, the open curve of class 5 is the
// Bézier curve of the polygon (handbook 2.6, Figure 2.61).
#include "opengeom.h"

const int PNum = 7;
const int Classes[4] = { 0, 1, 2, 5 };
NUBS2d Open[4], Closed[4];

void Scene::Init( )
{
  const P2d Shape[PNum] = { P2d( -2.2, -1.6 ), P2d( -2.4, 1.4 ), P2d( -0.8, 2.2 ), P2d( 0, 0 ),
                            P2d( 1.0, 2.2 ), P2d( 2.4, 1.0 ), P2d( 2.0, -1.8 ) };
  for ( int j = 0; j < 4; j++ )
  {
    P2d P[PNum], Q[PNum];
    for ( int i = 0; i < PNum; i++ )
    {
      P[i] = Shape[i] + V2d( -10.5 + 7 * j, 3.5 );
      Q[i] = Shape[i] + V2d( -10.5 + 7 * j, -3.5 );
    }
    Open[j].Def( Black, 200, PNum, P, Classes[j] );
    Closed[j].Def( Black, 200, PNum, Q, Classes[j], true );
  }
}

void Scene::Draw( )
{
  for ( int j = 0; j < 4; j++ )
  {
    Open[j].DrawControlPolygon( Blue, THIN );
    Open[j].MarkControlPoints( Blue, 0.12, 0.08 );
    Open[j].Draw( THICK );
    // The closed curve's polygon: the given points, closed.
    for ( int i = 0; i < PNum; i++ )
      StraightLine2d( Blue, Closed[j].GetControlPoint( i ), Closed[j].GetControlPoint( ( i + 1 ) % PNum ), THIN );
    Closed[j].MarkControlPoints( Blue, 0.12, 0.08 );
    Closed[j].Draw( THICK );
    PrintString( Black, -11.5 + 7 * j, 7.2, "C%d, order %d", Classes[j], Open[j].GetOrder( ) );
  }
  PrintString( Black, -11.5, 0.2, "closed" );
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
    xyCoordinates( -14.0, 14.0, -7.0, 8.0 );
}
