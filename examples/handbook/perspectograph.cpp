// perspectograph: a mechanical device for perspective figures (handbook 2.3, Example 2.21,
// Figure 2.27). A point M runs along a figure F (an astroid); the lines l1 = MO1, l2 = MO2 to two
// fixed points meet the guiding line s (parallel to O1O2) in P1, P2. Sliders on s carry R1, R2 at
// the distance Dist from P1, P2, so R1R2 = P1P2; R1 and R2 are opposite vertices of a jointed
// rhombus r1 of side Length, and at R2 a congruent rhombus r2 is joined whose edges meet those of
// r1 at right angles. The vertex N of r2 opposite R2 lies on the normal of s through R2 at the
// distance R1R2 = P1P2 from s: N is a projective function of P1 and P2, and so is M, so N runs on
// a figure F' perspective to F. Where P1P2 > 2·Length the rhombus cannot close: the mechanism
// gives a warning and is not drawn, as in the handbook.
#include "opengeom.h"

const P2d O1( 9, 3 );
const P2d O2( O1.x, -7 );
const Real Dist = 3.5;
const Real Length = 0.9 * Dist;
const StrL2d S( Origin2d, V2d( O2, O1 ) );
PathCurve2d PathM, PathN;
Real T, Delta;
Boolean Invalid;

// the figure F: an astroid
P2d PathPoint( Real t )
{
  Real r = 5;
  return P2d( -r * pow( cos( t ), 3 ) - 6, r * pow( sin( t ), 3 ) - 3.2 );
}

// The jointed rhombus with the opposite vertices P and Q and side Length; its other vertices
// V, W (V on the left of PQ).
void Rhombus( const P2d &P, const P2d &Q, P2d &V, P2d &W )
{
  V2d d = Q - P;
  const Real h = sqrt( Length * Length - 0.25 * ( d * d ) );
  d.Normalize( );
  V = 0.5 * ( P + Q ) + h * d.Normal( );
  W = 0.5 * ( P + Q ) - h * d.Normal( );
}

// The joints of the mechanism for the position M of the tracing point.
struct Linkage
{
  P2d P1, P2, R1, R2, V, W, V2, W2, N;
};

// Computes the linkage for M; false where the rhombus cannot close (P1P2 > 2·Length).
Boolean Compute( const P2d &M, Linkage &k )
{
  StrL2d l1( M, O1 ), l2( M, O2 );
  k.P1 = l1 * S;
  k.P2 = l2 * S;
  if ( k.P1.Distance( k.P2 ) > 2 * Length )
    return false;
  const V2d u = S.GetDir( );
  k.R1 = k.P1 + Dist * u;
  k.R2 = k.P2 + Dist * u;
  Rhombus( k.R1, k.R2, k.V, k.W );
  // r2 is r1 turned through 90° about R2, towards O1 and O2: its edges at R2 are normal to r1's
  const Real turn = S.OrientedDistance( O1 ) * ( ( k.R1 - k.R2 ) * u ) > 0 ? 90 : -90;
  k.V2 = k.V, k.W2 = k.W, k.N = k.R1;
  k.V2.Rotate( k.R2, turn );
  k.W2.Rotate( k.R2, turn );
  k.N.Rotate( k.R2, turn );
  return true;
}

void DrawRhombus( const P2d &P, const P2d &V, const P2d &Q, const P2d &W )
{
  StraightLine2d( Black, P, V, THICK );
  StraightLine2d( Black, V, Q, THICK );
  StraightLine2d( Black, Q, W, THICK );
  StraightLine2d( Black, W, P, THICK );
  V.Mark( Black, 0.12, 0.06 );
  W.Mark( Black, 0.12, 0.06 );
}

void DrawAndMark( const P2d &M, const Linkage &k )
{
  StrL2d l1( M, O1 ), l2( M, O2 );
  l1.Draw( Gray, -1, l1.GetParameter( O1 ) + 1, THIN );
  l2.Draw( Gray, -1, l2.GetParameter( O2 ) + 1, THIN );
  // the sliders on s
  StraightLine2d( DarkBlue, k.P1, k.R1, VERY_THICK );
  StraightLine2d( DarkBlue, k.P2, k.R2, VERY_THICK );
  DrawRhombus( k.R1, k.V, k.R2, k.W );
  DrawRhombus( k.R2, k.V2, k.N, k.W2 );
  M.Mark( Red, 0.18 );
  k.N.Mark( Magenta, 0.2 );
  k.P1.Mark( DarkBlue, 0.16, 0.08 );
  k.P2.Mark( DarkBlue, 0.16, 0.08 );
  k.R1.Mark( Black, 0.16, 0.08 );
  k.R2.Mark( Black, 0.16, 0.08 );
  M.AttachString( Red, -0.9, 0.3, "M" );
  k.N.AttachString( Magenta, 0.35, 0.2, "N" );
  // the sliders' points on the left of s, the rhombus's on the right: P and R may come close
  k.P1.AttachString( DarkBlue, -1.1, -0.2, "P1" );
  k.P2.AttachString( DarkBlue, -1.1, -0.2, "P2" );
  k.R1.AttachString( Black, 0.3, -0.2, "R1" );
  k.R2.AttachString( Black, 0.3, -0.2, "R2" );
}

L2d WholeF, WholeFp;  // F and F' whole

void Scene::Init( )
{
  PathM.Def( Red, 3000 );
  PathN.Def( Magenta, 3000 );
  const int n = 361;
  WholeF.Def( Pink, n );
  WholeFp.Def( Pink, n );
  Linkage k;
  for ( int i = 1; i <= n; i++ )
  {
    const P2d M = PathPoint( 2 * PI * ( i - 1 ) / ( n - 1 ) );
    WholeF[i] = M;
    WholeFp[i] = Compute( M, k ) ? k.N : WholeFp[i > 1 ? i - 1 : 1];
  }
  T = 0;
  Delta = 0.02;
  AllowRestart( );
}

void Scene::Draw( )
{
  S.Draw( Black, -9, 9, MEDIUM );
  O1.Mark( Black, 0.2, 0.1 );
  O2.Mark( Black, 0.2, 0.1 );
  O1.AttachString( Black, 0.3, 0.2, "O1" );
  O2.AttachString( Black, 0.3, 0.2, "O2" );
  S.InBetweenPoint( 8.2 ).AttachString( Black, 0.3, 0, "s" );
  // F and F' named at their centres, where M and N never come
  const P2d centre( -6, -3.2 );
  Linkage c;
  centre.AttachString( Red, -0.2, -0.2, "F" );
  if ( Compute( centre, c ) )
    c.N.AttachString( Magenta, -0.2, -0.2, "F'" );
  WholeF.Draw( THIN );
  WholeFp.Draw( THIN );
  PathM.Draw( MEDIUM );
  PathN.Draw( MEDIUM );
  const P2d M = PathPoint( T );
  Linkage k;
  Invalid = !Compute( M, k );
  if ( Invalid )
    PrintString( Red, -13, 8.5, "invalid position of the mechanism" );
  else
    DrawAndMark( M, k );
}

void Scene::Animate( )
{
  P2d X = PathPoint( T );
  // M may not pass the guiding line: there the mechanism would jump
  if ( S.Distance( X ) < 0.3 )
    Delta = -Delta;
  Linkage k;
  if ( Compute( X, k ) )
  {
    PathM.AddPoint( X );
    PathN.AddPoint( k.N );
  }
  T += Delta;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -10.0, 9.0 );
  }
}
