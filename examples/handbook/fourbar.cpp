// fourbar: a four-bar linkage — the crank LA turns about L, the rocker MB swings about M — and the
// coupler curves of three points carried by the coupler rod AB (handbook 2.3, the coupler motion
// of Example 2.24 and [14]).
#include "opengeom.h"

FourBarLinkage Mechanism;
const int NC = 3;          // coupler points
P2d C0[NC];                // their initial positions
PathCurve2d Path[NC];      // their paths so far
L2d CouplerCurve[NC];      // the whole coupler curves
const Color PathCol[NC] = { Red, Blue, Green };
const Real Speed = 2;      // degrees of the crank a frame

void Scene::Init( )
{
  // a crank-rocker (Grashof): LA = 2 < LM = 7, MB = 5, AB = 6
  P2d L( -4, -3 ), M( 3, -3 ), A( -4, -1 );
  Circ2d a, m;
  a.Def( NoColor, A, 6 );
  m.Def( NoColor, M, 5 );
  P2d B1, B2;
  a.SectionWithCircle( m, B1, B2 );
  Mechanism.Def( L, M, A, B1.y > B2.y ? B1 : B2 );
  // coupler points: the midpoint of AB and two points off the rod
  P2d A0 = Mechanism.GetA( ), B0 = Mechanism.GetB( );
  V2d n = B0 - A0;
  n.Normalize( );
  C0[0] = 0.5 * ( A0 + B0 );
  C0[1] = A0 + 3 * n + 3 * n.Normal( );
  C0[2] = B0 + 2 * n - 1.5 * n.Normal( );
  for ( int i = 0; i < NC; i++ )
  {
    Path[i].Def( PathCol[i], 400 );
    Mechanism.GetCouplerCurve( LightGray, C0[i], 361, CouplerCurve[i] );
  }
  AllowRestart( );
}

void Scene::Draw( )
{
  for ( int i = 0; i < NC; i++ )
  {
    CouplerCurve[i].Draw( THIN );
    Path[i].Draw( MEDIUM );
  }
  // the coupler as a triangle-fan of rods carrying the coupler points
  P2d A = Mechanism.GetA( ), B = Mechanism.GetB( );
  for ( int i = 1; i < NC; i++ )
  {
    P2d C = Mechanism.CouplerPoint( C0[i] );
    StraightLine2d( Gray, A, C, THIN );
    StraightLine2d( Gray, B, C, THIN );
  }
  StraightLine2d( DarkGray, Mechanism.GetL( ), Mechanism.GetM( ), THIN );
  Mechanism.Draw( Black, THICK, 0.18 );
  for ( int i = 0; i < NC; i++ )
    Mechanism.CouplerPoint( C0[i] ).Mark( PathCol[i], 0.15 );
  Mechanism.GetL( ).AttachString( Black, -0.75, -0.65, "L" );
  Mechanism.GetM( ).AttachString( Black, 0.35, -0.65, "M" );
  // A and B labelled on the side away from the fixed line LM
  Mechanism.GetA( ).AttachString( Black, -0.7, 0.3, "A" );
  Mechanism.GetB( ).AttachString( Black, 0.35, 0.3, "B" );
  PrintString( Black, -8.5, 5.6, "four-bar linkage: crank LA, coupler AB, rocker MB" );
  PrintString( Black, -8.5, 5.0, "crank angle %.1f°", Mechanism.CrankAngle( ) );
}

void Scene::Animate( )
{
  // the paths grow here, not in Draw, so that any frame shows the whole path up to it
  for ( int i = 0; i < NC; i++ )
    Path[i].AddPoint( Mechanism.CouplerPoint( C0[i] ) );
  Mechanism.Rotate( Speed );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -9.0, 9.0, -5.5, 6.0 );
  }
}
