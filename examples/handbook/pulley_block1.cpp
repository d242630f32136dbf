// pulley_block1: the simplest pulley block — a rope fixed at F runs under the loose pulley M2
// (which carries the load) and over the fixed pulleys M1 and S to its end D. Pulling D down by v
// lifts the load by v/2: it seems to weigh half as much (handbook 2.3, Example 2.22, Figure 2.28
// left). The rope is drawn of straight pieces and exact arcs, so its length can be measured.
#include "opengeom.h"

const Real Rad = 0.8;                 // radius of the pulleys
const P2d M1( 0, 6 ), S( 4.5, 3.5 );  // the fixed pulleys
const Real Ceiling = 8;
const P2d F( M1.x - 3 * Rad, Ceiling );  // where the rope is fixed
const Real Min = 3 * Rad, Max = Min + 4.5;
PulsingReal L;  // the distance M1M2

// The points of contact T[0], T[1] of the tangents from P to the circle (Mid, Rad); the number of
// real solutions (handbook listing).
int CircleTangents( P2d Mid, Real Rad, const P2d &P, P2d T[2] )
{
  Real d = Mid.Distance( P );
  if ( d < fabs( Rad ) )
    return 0;
  if ( d == Rad )
  {
    T[0] = P;
    T[1] = P;
    return 1;
  }
  Real x = Rad * Rad / d;
  Real y = Sqrt( Rad * Rad - x * x );
  V2d v = P - Mid;
  v.Normalize( );
  T[0] = Mid + x * v + y * V2d( -v.y, v.x );
  T[1] = Mid + x * v - y * V2d( -v.y, v.x );
  return 2;
}

// Two short crossing lines on a pulley, turned through `phi` (radians), to show its rotation.
void ShowRotation( const P2d &M, Real phi )
{
  StrL2d s1( M, V2d( cos( phi ), sin( phi ) ) );
  StrL2d s2 = s1;
  s2.Rotate( M, 90 );
  s1.Draw( Black, -Rad, Rad, THIN );
  s2.Draw( Black, -Rad, Rad, THIN );
}

void DrawPulley( const P2d &M, Real phi, const Color &col )
{
  RegPoly2d pulley;
  pulley.Def( col, M, Rad, 60, FILLED );
  pulley.Draw( THIN );
  ShowRotation( M, phi );
  M.Mark( Black, 0.12, 0.06 );
}

void Scene::Init( )
{
  L.Def( 0.5 * ( Min + Max ), -0.05, Min, Max, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  const Real l = L;
  const P2d M2( M1.x - 2 * Rad, M1.y - l );
  // the rope's end: its length is constant, so D goes down by 2 when M2 comes up by 1
  const P2d D( S.x + Rad, S.y - 2 * Max - 2 + 2 * l );

  // ceiling and suspensions
  StraightLine2d( DarkGray, P2d( -6, Ceiling ), P2d( 7, Ceiling ), VERY_THICK );
  StraightLine2d( DarkGray, M1, P2d( M1.x, Ceiling ), MEDIUM );
  StraightLine2d( DarkGray, S, P2d( S.x + 2.5, Ceiling ), MEDIUM );

  // the rope: F down to M2, half round M2, up to M1, over M1 and down the common tangent to S,
  // round S and down to D
  StraightLine2d( Black, F, P2d( F.x, M2.y ), THICK );
  Sector2d arc;
  arc.Def( Black, P2d( M2.x - Rad, M2.y ), M2, 180, 10, EMPTY );
  arc.Draw( true, THICK );
  StraightLine2d( Black, P2d( M2.x + Rad, M2.y ), P2d( M1.x - Rad, M1.y ), THICK );
  StrL2d s;
  s.Def( M1, S );
  s = s.GetParallel( Rad );  // the common tangent on the upper side
  const P2d T1 = s.NormalProjectionOfPoint( M1 ), T2 = s.NormalProjectionOfPoint( S );
  arc.Def( Black, P2d( M1.x - Rad, M1.y ), M1, Angle( V2d( -1, 0 ), T1 - M1 ), 10, EMPTY );  // clockwise
  arc.Draw( true, THICK );
  StraightLine2d( Black, T1, T2, THICK );
  arc.Def( Black, T2, S, Angle( T2 - S, V2d( 1, 0 ) ), 10, EMPTY );
  arc.Draw( true, THICK );
  StraightLine2d( Black, P2d( S.x + Rad, S.y ), D, THICK );

  // pulleys: the rope runs over M1 and S with the speed of D, M2 turns half as fast
  const Real travel = 2 * ( l - Min );
  DrawPulley( M1, -travel / Rad, LightBlue );
  DrawPulley( S, -travel / Rad, LightBlue );
  DrawPulley( M2, -0.5 * travel / Rad, LightGreen );

  // the load hangs from M2; the hand pulls at D
  const P2d H( M2.x, M2.y - 1.6 );
  StraightLine2d( DarkGray, M2, H, MEDIUM );
  Poly2d weight;
  weight.Def( Brown, 4, FILLED );
  weight[1]( H.x - 0.9, H.y - 1.4 );
  weight[2]( H.x + 0.9, H.y - 1.4 );
  weight[3]( H.x + 0.6, H.y );
  weight[4]( H.x - 0.6, H.y );
  weight.Draw( THIN );
  D.Mark( Red, 0.2 );
  F.Mark( Black, 0.12 );
  // the names of the text: the pulleys' inside their discs, clear of the rope
  M1.AttachString( Black, 0.12, 0.1, "M1" );
  M2.AttachString( Black, 0.12, 0.1, "M2" );
  S.AttachString( Black, 0.12, 0.1, "S" );
  F.AttachString( Black, -0.75, -0.6, "F" );
  D.AttachString( Red, 0.35, -0.2, "D" );
  PrintString( Black, -6.5, 9, "pulling D down by v lifts the load by v/2" );
}

void Scene::Animate( )
{
  L.Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -7.0, 11.0, -8.5, 9.5 );
  }
}
