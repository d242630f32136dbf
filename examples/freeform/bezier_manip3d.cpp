// bezier_manip3d: a manipulator for Bézier patches, as bezier_manip is for curves. Start the
// animation, then move the active control point with l and r (x), f and b (y), u and d (z),
// choose it with + and -, halve or double the step with i and I, elevate the degree in u or v
// with e or E and print the net with p (spline surfaces, end of chapter 3).
#include "opengeom.h"

BezierSurface Patch;
int Index = 0;           // index of the control point that is to be changed (row by row)
Real Increment = 0.25;   // increment for changing

void PrintData( )
{
  for ( int i = 0; i < Patch.GetPointNumU( ); i++ )
    for ( int j = 0; j < Patch.GetPointNumV( ); j++ )
      Patch.GetControlPoint( i, j ).Print( );
}

void Scene::Init( )
{
  P3d P[4][4];
  for ( int i = 0; i < 4; i++ )
    for ( int j = 0; j < 4; j++ )
      P[i][j]( 3 * i - 4.5, 3 * j - 4.5, ( i == 0 || i == 3 || j == 0 || j == 3 ) ? 0 : 4 );
  Patch.Def( Yellow, 31, 31, P );
  Index = 5;
  Increment = 0.25;
  AllowRestart( );
}

void Scene::Draw( )
{
  const int m = Patch.GetPointNumV( ), n = Patch.GetPointNumU( ) * m;
  int i = Index / m, j = Index % m;
  P3d P = Patch.GetControlPoint( i, j );
  switch ( TheKeyPressed( ) )
  {
  case 'l': P.x -= Increment; Patch.SetControlPoint( i, j, P ); break;
  case 'r': P.x += Increment; Patch.SetControlPoint( i, j, P ); break;
  case 'f': P.y -= Increment; Patch.SetControlPoint( i, j, P ); break;
  case 'b': P.y += Increment; Patch.SetControlPoint( i, j, P ); break;
  case 'u': P.z += Increment; Patch.SetControlPoint( i, j, P ); break;
  case 'd': P.z -= Increment; Patch.SetControlPoint( i, j, P ); break;
  case '+': Index = ( Index + 1 ) % n; break;
  case '-': Index = ( Index + n - 1 ) % n; break;
  case 'i': Increment *= 0.5; break;
  case 'I': Increment *= 2; break;
  case 'e': Patch.ElevateDegreeU( 1 ); Index = ( Index / m ) * m + Index % m; break;
  case 'E': Patch.ElevateDegreeV( 1 ); Index = ( Index / m ) * ( m + 1 ) + Index % m; break;
  case 'p': PrintData( ); break;
  }
  i = Index / Patch.GetPointNumV( );
  j = Index % Patch.GetPointNumV( );
  P = Patch.GetControlPoint( i, j );

  Patch.Shade( SMOOTH, REFLECTING );
  Patch.Contour( Black, MEDIUM );
  Patch.DrawControlNet( Blue, THIN );
  Patch.MarkControlPoints( Blue, 0.15, 0.1 );
  P.Mark( Red, 0.3, 0.2 );

  const Real x = -13, y = 9;
  PrintString( Black, x, y, "Start Animation (Ctrl + 'f'), then manipulate the control points:" );
  PrintString( Green, x, y - 1, "'l', 'r'...x -/+     'f', 'b'...y -/+     'u', 'd'...z +/-" );
  PrintString( Green, x, y - 1.7, "'+', '-'...index     'I', 'i'...double, half increment" );
  PrintString( Green, x, y - 2.4, "'e', 'E'...elevate degree in u, v     'p'...print data" );
  PrintString( Red, x, -8.2, "point (%d, %d) of %d x %d, increment = %.3f", i, j, Patch.GetPointNumU( ),
               Patch.GetPointNumV( ), Increment );
  PrintString( Red, x, -9, "P = (%.2f, %.2f, %.2f)", P.x, P.y, P.z );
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
    DefaultCamera( 17, -15, 9 );
}
