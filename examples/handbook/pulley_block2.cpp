// pulley_block2: a pulley block of N loose pulleys M[1] … M[N] under one fixed pulley M[0] — each
// hangs in its own rope, fixed at the ceiling on one side and tied to the axle of the pulley above
// on the other; the first rope runs over M[0] to the hand D. Each pulley rises half as fast as the
// one above it, so pulling D down by v lifts the load by v/2^N (handbook 2.3, Example 2.22,
// Figure 2.28 right; the handbook counts the fixed pulley in its N).
#include "opengeom.h"

const int N = 4;            // loose pulleys
const Real Rad = 0.6, DeltaY = 3.2, Ceiling = 8.5;
const Color Col[7] = { Red, Green, Blue, Orange, Magenta, Cyan, Yellow };
P2d M[N + 1];
PulsingReal L;              // how far M[1] has come up
L2d HalfCircle;

void Scene::Init( )
{
  M[0].Def( 0.5 * ( N + 2 ) * Rad, 6.5 );
  M[1].Def( M[0].x - 2 * Rad, M[0].y - DeltaY );
  int i;
  for ( i = 2; i <= N; i++ )
  {
    M[i] = M[i - 1];
    M[i].Translate( -Rad, -DeltaY );
  }
  L.Def( 0, 0.02, 0, DeltaY - 2.5 * Rad, HARMONIC );
  // the lower half of a circle about the origin, from ( −Rad, 0 ) to ( Rad, 0 )
  HalfCircle.Def( Black, 20 );
  Real t, delta = PI / 19;
  for ( i = 1, t = 0; i <= 20; i++, t += delta )
    HalfCircle[i]( -Rad * cos( t ), -Rad * sin( t ) );
  AllowRestart( );
}

void Scene::Draw( )
{
  const Real l = L;
  int i;
  for ( i = 1; i <= N; i++ )
    M[i].y = M[0].y - i * DeltaY + l / pow( 2, i - 1 );
  // the hand: the first rope is 2l shorter below M[1], so it comes out 2l longer below M[0]
  const P2d D( M[0].x + Rad, M[0].y - DeltaY - 1.5 - 2 * l );

  StraightLine2d( DarkGray, P2d( -4, Ceiling ), P2d( 6, Ceiling ), VERY_THICK );
  StraightLine2d( DarkGray, M[0], P2d( M[0].x, Ceiling ), MEDIUM );

  // the ropes: rope i comes down from the ceiling, runs under M[i] and up to the axle of M[i − 1]
  // (the first one over M[0] and down to D)
  for ( i = 1; i <= N; i++ )
  {
    StraightLine2d( Black, P2d( M[i].x - Rad, Ceiling ), P2d( M[i].x - Rad, M[i].y ), THICK );
    L2d h = HalfCircle;
    h.Translate( M[i].x, M[i].y );
    h.Draw( THICK );
    StraightLine2d( Black, P2d( M[i].x + Rad, M[i].y ), i == 1 ? P2d( M[0].x - Rad, M[0].y ) : M[i - 1], THICK );
  }
  // over the fixed pulley: the half circle reflected in its horizontal diameter
  L2d h = HalfCircle;
  h.Reflect( Xaxis2d );
  h.Translate( M[0].x, M[0].y );
  h.Draw( THICK );
  StraightLine2d( Black, P2d( M[0].x + Rad, M[0].y ), D, THICK );

  // the pulleys, with lines that show how fast they turn
  RegPoly2d Pulley;
  StrL2d s;
  V2d v;
  Real phi;
  for ( i = 0; i <= N; i++ )
  {
    Pulley.Def( Col[i % 7], M[i], Rad, 30, FILLED );
    Pulley.Shade( );
    phi = 2 * l / Rad / pow( 2, i == 0 ? 0 : i - 1 );
    if ( i == 0 )
      phi *= -1;
    v.Def( cos( phi ), sin( phi ) );
    s.Def( M[i], v );
    s.Draw( Black, -Rad, Rad, THIN );
    s.Rotate( M[i], 90 );
    s.Draw( Black, -Rad, Rad, THIN );
    M[i].Mark( Black, 0.1, 0.05 );
  }

  // the load under the last pulley, the hand at D
  const P2d H( M[N].x, M[N].y - 1.2 );
  StraightLine2d( DarkGray, M[N], H, MEDIUM );
  Poly2d weight;
  weight.Def( Brown, 4, FILLED );
  weight[1]( H.x - 0.8, H.y - 1.2 );
  weight[2]( H.x + 0.8, H.y - 1.2 );
  weight[3]( H.x + 0.5, H.y );
  weight[4]( H.x - 0.5, H.y );
  weight.Draw( THIN );
  D.Mark( Red, 0.2 );
  PrintString( Black, -6.5, 9.2, "%d loose pulleys: D down by v lifts the load by v/%d", N, 1 << N );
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
    xyCoordinates( -7.0, 9.0, -10.0, 9.5 );
  }
}
