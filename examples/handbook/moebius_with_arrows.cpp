// moebius_with_arrows: little arrows run around a Möbius strip along its centre line, each
// pointing along the surface normal carried continuously with it; after one round an arrow comes
// back on the other side of the strip — the surface has one side only (handbook preface,
// Figure 1.4 right).
#include "opengeom.h"

MoebiusStrip Strip;
const int ArrowNum = 7;
Real Tau;  // how far the first arrow has run (radians along the centre line)

// The normal carried along the centre line: after 2π the parametrisation's normal has turned
// over, so the carried one is minus it on every second round.
V3d CarriedNormal( Real tau )
{
  Real rounds = floor( tau / ( 2 * PI ) );
  Real u = tau - 2 * PI * rounds;
  V3d n = Strip.Normal( u, 0 );
  return ( (int) rounds % 2 == 0 ) ? n : -1.0 * n;
}

void DrawArrow( const Color &col, const P3d &foot, const V3d &dir, Real length )
{
  P3d tip = foot + length * dir;
  StraightLine3d( col, foot, foot + 0.7 * length * dir, THICK, 0.02 );
  // a head of two crossed triangles
  V3d side = dir ^ V3d( 0.3, 0.5, 0.8 );
  side.Normalize( );
  V3d other = dir ^ side;
  for ( int k = 0; k < 2; k++ )
  {
    V3d w = 0.12 * length * ( k == 0 ? side : other );
    Poly3d head;
    head.Def( col, std::vector<P3d>{ tip, foot + 0.65 * length * dir + w, foot + 0.65 * length * dir - w } );
    head.Shade( );
  }
}

void Scene::Init( )
{
  Strip.Def( Yellow, 6, 3.2, 120, 12 );
  Tau = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Strip.Shade( SMOOTH, REFLECTING );
  Strip.Contour( Black, MEDIUM );
  Strip.VLine( DarkGray, 0, THIN );
  for ( int k = 0; k < ArrowNum; k++ )
  {
    Real tau = Tau - 0.35 * k;
    if ( tau < 0 )
      continue;
    Real u = fmod( tau, 2 * PI );
    P3d foot = Strip.Point( u, 0 );
    // red on the first round, blue on the second: the same arrow, now on the other side
    Color col = ( (int) floor( tau / ( 2 * PI ) ) % 2 == 0 ) ? Red : Blue;
    DrawArrow( col, foot, CarriedNormal( tau ), 1.6 );
  }
  P3d( 6, 0, 0 ).Mark( Black, 0.15 );  // where the rounds start
}

void Scene::Animate( )
{
  Tau += 2 * PI / 120;
  if ( Tau > 4 * PI + 0.35 * ArrowNum )
    Tau = 0;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 18, -22, 22 );
    ParallelLight( 1, -1, 3 );
  }
}
