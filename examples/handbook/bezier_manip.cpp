// bezier_manip: a manipulator for Bézier curves. Start the animation, then move the active
// control point with u, d, l, r, choose it with + and -, halve or double the step with i and I,
// elevate the degree with e and print the control polygon with p (handbook 2.6, Example 2.35).
#include "opengeom.h"

BezierCurve2d BezierCurve;
int Index = 0;           // index of control point that is to be changed
Real Increment = 0.1;    // increment for changing

void PrintData( )
{
  int i, n = BezierCurve.GetPNum( );
  for ( i = 0; i < n; i++ )
    BezierCurve.GetControlPoint( i ).Print( );
}

void Scene::Init( )
{
  P2d P[4];
  P[0]( -10, -7 );
  P[1]( -8, 4 );
  P[2]( 5, 7 );
  P[3]( 10, -7 );
  BezierCurve.Def( Black, 200, 4, P );
  Index = 0;
  Increment = 0.1;
  AllowRestart( );
}

void Scene::Draw( )
{
  ShowAxes2d( Gray, -11, 9.5, -9, 9.5 );
  BezierCurve.Draw( VERY_THICK );
  BezierCurve.DrawControlPolygon( Blue, THICK );
  BezierCurve.MarkControlPoints( Blue, 0.15, 0.1 );

  P2d P = BezierCurve.GetControlPoint( Index );
  P.Mark( Red, 0.3, 0.2 );

  int key = TheKeyPressed( ), n = BezierCurve.GetPNum( );
  switch ( key )
  {
  case 'u':
    P.y += Increment;
    BezierCurve.SetControlPoint( Index, P );
    break;
  case 'd':
    P.y -= Increment;
    BezierCurve.SetControlPoint( Index, P );
    break;
  case 'l':
    P.x -= Increment;
    BezierCurve.SetControlPoint( Index, P );
    break;
  case 'r':
    P.x += Increment;
    BezierCurve.SetControlPoint( Index, P );
    break;
  case '+':
    Index++;
    Index %= n;
    break;
  case '-':
    Index--;
    if ( Index == -1 )
      Index = n - 1;
    break;
  case 'i':
    Increment *= 0.5;
    break;
  case 'I':
    Increment *= 2;
    break;
  case 'e':
    BezierCurve.ElevateDegree( 1 );
    break;
  case 'p':
    PrintData( );
    break;
  }

  // one column, a line every 0.75 units: the lines stay apart when the picture is narrower
  // than the window's 9 : 5 and letters take more room in world units
  const Real x = 10.4, y = 8.5, dy = 0.75;
  PrintString( Black, x, y, "Start Animation (Ctrl + 'f')," );
  PrintString( Black, x, y - dy, "then manipulate the control points:" );
  const char *keys[10] = { "'u'...move up", "'d'...move down", "'l'...move left", "'r'...move right",
                           "'+'...index++", "'-'...index--", "'I'...double increment",
                           "'i'...half increment", "'e'...elevate degree", "'p'...print data" };
  for ( int i = 0; i < 10; i++ )
    PrintString( Green, x + 0.5, y - ( 2.5 + i ) * dy, "%s", keys[i] );
  P = BezierCurve.GetControlPoint( Index );
  PrintString( Red, x, y - 13 * dy, "index = %2.0f", (Real) Index );
  PrintString( Red, x, y - 14 * dy, "increment = %2.2f", Increment );
  PrintString( Red, x, y - 15 * dy, "P.x = %2.2f", P.x );
  PrintString( Red, x, y - 16 * dy, "P.y = %2.2f", P.y );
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
    xyCoordinates( -12.0, 24.0, -10.0, 10.0 );
}
