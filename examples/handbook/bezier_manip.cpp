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

  const Real x = 10.4, y = 0;
  PrintString( Black, x, y + 8.5, "Start Animation (Ctrl + 'f')," );
  PrintString( Black, x, y + 8, "then manipulate the control points:" );
  PrintString( Green, x + 6, y + 6, "'u'...move up" );
  PrintString( Green, x + 6, y + 5.3, "'d'...move down" );
  PrintString( Green, x + 6, y + 4.6, "'l'...move left" );
  PrintString( Green, x + 6, y + 3.9, "'r'...move right" );
  PrintString( Green, x + 6, y + 2.2, "'+'...index++" );
  PrintString( Green, x + 6, y + 1.5, "'-'...index--" );
  PrintString( Green, x + 6, y + 0.8, "'I'...double increment" );
  PrintString( Green, x + 6, y + 0.1, "'i'...half increment" );
  PrintString( Green, x + 6, y - 0.6, "'e'...elevate degree" );
  PrintString( Green, x + 6, y - 1.3, "'p'...print data" );
  P = BezierCurve.GetControlPoint( Index );
  PrintString( Red, x, y + 6, "index = %2.0f", (Real) Index );
  PrintString( Red, x, y + 5.3, "increment = %2.2f", Increment );
  PrintString( Red, x, y + 4.6, "P.x = %2.2f", P.x );
  PrintString( Red, x, y + 3.9, "P.y = %2.2f", P.y );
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
