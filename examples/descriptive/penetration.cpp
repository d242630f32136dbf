// penetration: two prisms pierce each other — a horizontal triangular prism through an upright
// square one. Drawn is their union: the penetration curve (red) where the surfaces meet, and the
// edges of each prism outside the other, visible ones solid and hidden ones dashed. The
// triangular prism turns about its axis (handbook 5.1, descriptive geometry).
#include "opengeom.h"

Real Phi;

void Scene::Init( )
{
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Polyhedron upright, lying;
  upright.DefPrism( LightGray, { P2d( -2.5, -2.5 ), P2d( 2.5, -2.5 ), P2d( 2.5, 2.5 ), P2d( -2.5, 2.5 ) }, 9 );
  upright.Rotate( Zaxis, 20 );
  // an equilateral triangle of circumradius 2.6 in the plane x = 0, extruded along x
  std::vector<P2d> triangle;
  for ( int i = 0; i < 3; i++ )
    triangle.push_back( P2d( 2.6 * cos( Arc( 90 + 120 * i + Phi ) ), 2.6 * sin( Arc( 90 + 120 * i + Phi ) ) ) );
  lying.DefPrism( LightGray, triangle, 11 );
  lying.Translate( 0, 0, -5.5 );  // centred on its axis, the z-axis
  lying.Rotate( Yaxis, 90 );      // now along x
  lying.Translate( 0, 0.6, 4.5 );

  HiddenLines hidden;
  hidden.SetUnion( true );
  hidden.Add( upright, Black, THICK );
  hidden.Add( lying, Black, THICK );
  for ( const auto &chain : Penetration( upright, lying ) )
    hidden.AddLine( chain, Red, VERY_THICK );
  hidden.Draw( HIDDEN_DASHED, MEDIUM );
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
    DefaultCamera( 16, -30, 15 );
    ChangeTarget( 0, 0, 4 );
  }
}
