// stormy_ocean: a ship floating on a stormy ocean and, hopefully, not sinking. The sea is a sum of
// six trochoidal (Gerstner) waves; the ship sails across it, its height follows the water
// under it and its attitude the mean of the surface normals under its hull (handbook preface,
// Figure 1.2 right).
#include "opengeom.h"

TrochoidalSea Sea;

// The hull: u along the ship (bow at u = 1), v round the bottom from port (0) to starboard (π).
class Hull: public ParamSurface
{
public:
  virtual P3d SurfacePoint( Real u, Real v )
  {
    Real width = 1.3 * sqrt( 1 - pow( fabs( u ), 3 ) );
    Real depth = 1.1 * ( 1 - 0.6 * u * u );
    return P3d( 4 * u, width * cos( v ), -depth * sin( v ) + 0.25 * u * u );
  }
};

// The deck closes the hull at its rim (u along, w across from port −1 to starboard 1): without it
// the sea, which runs on under the ship, would show inside the open hull.
class Deck: public ParamSurface
{
public:
  virtual P3d SurfacePoint( Real u, Real w )
  {
    Real width = 1.3 * sqrt( 1 - pow( fabs( u ), 3 ) );
    return P3d( 4 * u, width * w, 0.25 * u * u );
  }
};

Hull ShipHull;
Deck ShipDeck;
Box Cabin, Funnel;
P3d ShipPos;
RotMatrix Attitude;
Real Heading;   // degrees
Real Time;

// The sea's normal under the point (x, y): at the particle that is there now.
V3d NormalUnder( Real x, Real y )
{
  P2d q = Sea.RestPositionAbove( x, y );
  return Sea.Normal( q.x, q.y );
}

void PlaceShip( )
{
  // sailing on a wide arc across the sea
  Heading = 20 + 0.04 * Deg( Time );
  ShipPos = P3d( -14 + 1.2 * Time * cos( Arc( Heading ) ), -8 + 1.2 * Time * sin( Arc( Heading ) ), 0 );
  V3d forward( cos( Arc( Heading ) ), sin( Arc( Heading ) ), 0 );
  V3d port( -forward.y, forward.x, 0 );
  // the water under bow, stern, port and starboard: height and tilt
  V3d n( 0, 0, 0 );
  Real h = 0;
  for ( int i = -1; i <= 1; i++ )
    for ( int j = -1; j <= 1; j++ )
    {
      P3d q = ShipPos + 3.5 * i * forward + 1.1 * j * port;
      n += NormalUnder( q.x, q.y );
      h += Sea.HeightAt( q.x, q.y );
    }
  // the rim half a unit above the mean water: the waves shorter than the ship, which it does not
  // follow, stay below the deck
  ShipPos.z = h / 9 + 0.5;
  RotMatrix turn, tilt;
  turn.Def( Arc( Heading ), Zdir );
  tilt.FromDirection( n );
  Attitude = tilt * turn;
}

void DefShip( )
{
  ShipHull.Def( Brown, 40, 16, -1, 1, 0, PI );
  ShipHull.MatrixMult( Attitude );
  ShipHull.Translate( ShipPos.ToVector( ) );
  ShipDeck.Def( Color( 0.75, 0.6, 0.4 ), 40, 8, -1, 1, -1, 1 );
  ShipDeck.MatrixMult( Attitude );
  ShipDeck.Translate( ShipPos.ToVector( ) );
  Cabin.Def( White, P3d( -2.2, -0.8, 0 ), P3d( 0.6, 0.8, 1.4 ) );
  Cabin.MatrixMult( Attitude );
  Cabin.Translate( ShipPos.ToVector( ) );
  Funnel.Def( Red, P3d( -1.4, -0.3, 1.4 ), P3d( -0.8, 0.3, 2.6 ) );
  Funnel.MatrixMult( Attitude );
  Funnel.Translate( ShipPos.ToVector( ) );
}

void Scene::Init( )
{
  std::vector<TrochoidalWave> waves = {
    { 0.56, 22, 0, 0 }, { 0.31, 13, 25, 1 }, { 0.18, 8, -40, 2 }, { 0.10, 5, 70, 0.5 },
    { 0.057, 3, -15, 1.5 }, { 0.029, 1.8, 110, 2.5 } };
  Sea.Def( Color( 0.1, 0.35, 0.6 ), waves, 160, -25, 25, -25, 25 );
  Time = 0;
  Sea.SetTime( Time );
  PlaceShip( );
  DefShip( );
  AllowRestart( );
}

void Scene::Draw( )
{
  Sea.Shade( SMOOTH, REFLECTING );
  ShipHull.Shade( SMOOTH, REFLECTING );
  ShipHull.Contour( Black, THIN );
  ShipDeck.Shade( SMOOTH, REFLECTING );
  Cabin.ShadeWithContour( Black, THIN );
  Funnel.ShadeWithContour( Black, THIN );
  // the mast
  StraightLine3d( Black, ShipPos + Attitude * V3d( 1.5, 0, 0 ), ShipPos + Attitude * V3d( 1.5, 0, 4 ), THICK );
}

void Scene::Animate( )
{
  Time += 0.05;
  Sea.SetTime( Time );
  PlaceShip( );
  DefShip( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 16, -44, 20 );
    ChangeTarget( -4, 0, 0 );
    ParallelLight( -2, -3, 4 );
  }
}
