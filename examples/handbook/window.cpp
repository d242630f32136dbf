// window: the manipulator of a complex window opener — arms AD, CD, BE, DE linked by joints of
// revolution, A fixed on the wall w, B and C sliding on it; the keys move B (k up, j down) and C
// (d up, f down), i/u double/halve B's step, e/r C's step (handbook 2.3, Example 2.20,
// Figures 2.25 and 2.26). Where the arms cannot close the mechanism "won't move": it keeps its
// last valid position and says so.
#include "opengeom.h"

// the wall w is the y-axis; the window opens to the right (outside)
const P2d A( 0, 0 );
const Real AD = 2.2, CD = 2.2, BE = 3.0, DE = 4.2;
const Real PaneLength = 6.5;  // the window pane lies on the ray D→E
P2d B, C, D, E;
P2d B_old, C_old, D_old, E_old;
Real Delta_B, Delta_C, Factor_B, Factor_C;
Boolean Blocked;

void ResetPoints( )
{
  B = B_old;
  C = C_old;
  D = D_old;
  E = E_old;
  Blocked = true;
}

// D lies on the circles about A and C with radii AD and CD; of two solutions take the one nearer
// to the old position of D (the mechanism moves continuously).
P2d CalcD( P2d inA, P2d inC )
{
  Circ2d a, c;
  a.Def( NoColor, inA, AD );
  c.Def( NoColor, inC, CD );
  P2d D1, D2;
  int n = a.SectionWithCircle( c, D1, D2 );
  if ( n == 0 ) // no real solution
  {
    ResetPoints( );
    return D_old;
  }
  if ( D1.Distance( D_old ) < D2.Distance( D_old ) )
    return D1;
  else
    return D2;
}

P2d CalcE( P2d inB, P2d inD )
{
  Circ2d b, d;
  b.Def( NoColor, inB, BE );
  d.Def( NoColor, inD, DE );
  P2d E1, E2;
  int n = b.SectionWithCircle( d, E1, E2 );
  if ( n == 0 )
  {
    ResetPoints( );
    return E_old;
  }
  if ( E1.Distance( E_old ) < E2.Distance( E_old ) )
    return E1;
  else
    return E2;
}

void Scene::Init( )
{
  B.Def( 0, 5.5 );
  C.Def( 0, 2.6 );
  // a first position, half open: D and E on the outer side of the wall
  D_old.Def( 3, 1 );
  E_old.Def( 3, 6 );
  D = CalcD( A, C );
  E = CalcE( B, D );
  Delta_B = Delta_C = 0;
  Factor_B = Factor_C = 1;
  Blocked = false;
  AllowRestart( );
}

void Scene::Draw( )
{
  // the wall with its hatching (the room is on the left) and the window sill
  StraightLine2d( DarkGray, P2d( 0, -3 ), P2d( 0, 9 ), VERY_THICK );
  for ( Real y = -3; y < 9; y += 0.6 )
    StraightLine2d( Gray, P2d( 0, y ), P2d( -0.5, y - 0.5 ), THIN );
  StraightLine2d( DarkGray, P2d( 0, -0.6 ), P2d( 1.6, -0.6 ), THICK );

  // the window pane on the ray D→E, silvered on one side
  V2d dir = E - D;
  dir.Normalize( );
  P2d P = D + PaneLength * dir;
  StraightLine2d( LightBlue, D, P, 9 );
  StraightLine2d( Gray, D + 0.12 * dir.Normal( ), P + 0.12 * dir.Normal( ), THIN );

  // the arms and joints
  StraightLine2d( Black, A, D, THICK );
  StraightLine2d( Black, C, D, THICK );
  StraightLine2d( Black, B, E, THICK );
  StraightLine2d( Black, D, E, MEDIUM );
  A.Mark( Black, 0.2, 0.1 );
  B.Mark( Red, 0.2 );
  C.Mark( Green, 0.2 );
  D.Mark( Black, 0.15 );
  E.Mark( Black, 0.15 );
  A.AttachString( Black, -0.8, -0.1, "A" );
  B.AttachString( Red, -0.8, -0.1, "B" );
  C.AttachString( Green, -0.8, -0.1, "C" );
  D.AttachString( Black, 0.3, -0.4, "D" );
  E.AttachString( Black, 0.3, 0.1, "E" );

  PrintString( Black, -11, 8.6, "k / j: B up / down (step %.3f)", 0.1 * Factor_B );
  PrintString( Black, -11, 7.8, "d / f: C up / down (step %.3f)", 0.1 * Factor_C );
  PrintString( Black, -11, 7.0, "i / u: double / halve B's step" );
  PrintString( Black, -11, 6.2, "e / r: double / halve C's step" );
  if ( Blocked )
    PrintString( Red, -11, -2.5, "the mechanism won't move in this direction" );
}

void Scene::Animate( )
{
  // The key of this frame sets the step, and the step is used (and reset) at once: a frame
  // without a key leaves the window where it is.
  int key = TheKeyPressed( );
  switch ( key )
  {
    case 'k':
      Delta_B = Factor_B * 0.1;
      break;
    case 'j':
      Delta_B = -Factor_B * 0.1;
      break;
    case 'd':
      Delta_C = Factor_C * 0.1;
      break;
    case 'f':
      Delta_C = -Factor_C * 0.1;
      break;
    case 'i':
      Factor_B *= 2;
      break;
    case 'u':
      Factor_B *= 0.5;
      break;
    case 'e':
      Factor_C *= 2;
      break;
    case 'r':
      Factor_C *= 0.5;
      break;
  }
  if ( Delta_B == 0 && Delta_C == 0 )
    return;
  B_old = B;
  C_old = C;
  D_old = D;
  E_old = E;
  Blocked = false;
  B.Translate( 0, Delta_B );
  Delta_B = 0;
  C.Translate( 0, Delta_C );
  Delta_C = 0;
  D = CalcD( A, C );
  if ( !Blocked )
    E = CalcE( B, D );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -11.5, 8.5, -3.5, 9.5 );  // the keys on the left, the opened pane reaches x = 8
  }
}
