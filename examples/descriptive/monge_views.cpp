// monge_views: Monge's method — a house with a chimney in top view (below the ground line x12),
// front view (above it) and side view (right of x23), joined by ordinate lines; hidden edges
// dashed, the curve where the chimney pierces the roof drawn in each view. The house turns
// slowly about a vertical axis (handbook 5.1, descriptive geometry).
#include "opengeom.h"

MongeSheet Sheet;
Polyhedron House, Chimney;
Real Phi;

// The house: a block 6 × 4 × 3.2 under a gable roof with its ridge at height 5.2, along x.
void MakeHouse( Polyhedron &house )
{
  const Real a = 3, b = 2, h = 3.2, r = 5.2;
  std::vector<P3d> v = {
    P3d( -a, -b, 0 ), P3d( a, -b, 0 ), P3d( a, b, 0 ), P3d( -a, b, 0 ),
    P3d( -a, -b, h ), P3d( a, -b, h ), P3d( a, b, h ), P3d( -a, b, h ),
    P3d( -a, 0, r ), P3d( a, 0, r ) };
  std::vector<O3d::Face> f = {
    { 3, 2, 1, 0 },            // floor
    { 0, 1, 5, 4 },            // front wall
    { 2, 3, 7, 6 },            // back wall
    { 1, 2, 6, 9, 5 },         // right gable
    { 3, 0, 4, 8, 7 },         // left gable
    { 4, 5, 9, 8 },            // front roof
    { 6, 7, 8, 9 } };          // back roof
  house.Def( LightGray, v, f );
}

void Scene::Init( )
{
  Sheet.Def( 0, 2 );  // frontal plane y = 0, profile plane x = 2
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // the objects of this frame: the house turned through Phi, moved to its place
  MakeHouse( House );
  Chimney.DefPrism( LightGray, { P2d( 0.8, 0.6 ), P2d( 1.8, 0.6 ), P2d( 1.8, 1.4 ), P2d( 0.8, 1.4 ) }, 6.2 );
  Chimney.Translate( 0, 0, 0.2 );
  const StrL3d axis( P3d( 0, 0, 0 ), V3d( 0, 0, 1 ) );
  House.Rotate( axis, Phi );
  Chimney.Rotate( axis, Phi );
  House.Translate( -5.5, -5, 0 );
  Chimney.Translate( -5.5, -5, 0 );

  HiddenLines hidden;
  hidden.SetUnion( true );  // one solid: no edges of the chimney inside the house
  hidden.Add( House, Black, THICK );
  hidden.Add( Chimney, Black, THICK );
  for ( const auto &chain : Penetration( House, Chimney ) )
    hidden.AddLine( chain, Red, THICK );
  Sheet.Draw( hidden, true, HIDDEN_DASHED, MEDIUM );

  Sheet.DrawGroundLines( Black, -14, 12, -10, 9 );
  // ordinate lines of the ridge's ends
  const P3d ridge[2] = { House.Vertices( )[ 8 ], House.Vertices( )[ 9 ] };
  Sheet.DrawOrdinates( ridge[ 0 ], LightBlue );
  Sheet.DrawOrdinates( ridge[ 1 ], LightBlue );
  Sheet.MarkPoint( ridge[ 0 ], Blue, "A" );
  Sheet.MarkPoint( ridge[ 1 ], Blue, "B", false );  // B''' = A''' in this position
  PrintString( Gray, -14, 8.2, "front view" );
  PrintString( Gray, -14, -9.3, "top view" );
  PrintString( Gray, 7, 8.2, "side view" );
}

void Scene::Animate( )
{
  Phi += 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -15.0, 13.0, -10.0, 9.0 );
  }
}
