// hidden_lines: the classic line drawing of descriptive geometry — a house-shaped block, a
// dodecahedron and a torus, each edge and silhouette split where the images of contours in front
// cross it, its invisible parts dashed; computed exactly for the current view (turn the camera
// in the window and the drawing follows). The torus turns (handbook 5.1, descriptive geometry).
#include "opengeom.h"

Polyhedron House;
RegDodecahedron Dodecahedron;
Torus Ring;
Real Phi;

void Scene::Init( )
{
  std::vector<P3d> v = {
    P3d( -3, -2, 0 ), P3d( 3, -2, 0 ), P3d( 3, 2, 0 ), P3d( -3, 2, 0 ),
    P3d( -3, -2, 3 ), P3d( 3, -2, 3 ), P3d( 3, 2, 3 ), P3d( -3, 2, 3 ),
    P3d( -3, 0, 5 ), P3d( 3, 0, 5 ) };
  std::vector<O3d::Face> f = {
    { 3, 2, 1, 0 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 9, 5 }, { 3, 0, 4, 8, 7 }, { 4, 5, 9, 8 }, { 6, 7, 8, 9 } };
  House.Def( Gray, v, f );
  House.Translate( -8, 0, 0 );
  Dodecahedron.Def( Gray, 2.2 );
  Dodecahedron.Translate( 7, 6, 3.2 );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Ring.Def( Gray, P3d( 0, 0, 0 ), 4, 1.3, 80, 40 );
  Ring.Rotate( Xaxis, 55 + 20 * sin( Arc( Phi ) ) );
  Ring.Rotate( Zaxis, Phi );
  Ring.Translate( 3, -3, 5.6 );

  HiddenLines hidden;
  hidden.Add( House, Black, THICK );
  hidden.Add( Dodecahedron, Black, THICK );
  hidden.Add( Ring, Black, THICK, 160, 80 );
  // the ground: a square whose border is hidden where the solids stand on it
  hidden.AddPolygon( { P3d( -12, -12, 0 ), P3d( 12, -12, 0 ), P3d( 12, 12, 0 ), P3d( -12, 12, 0 ) }, Gray, MEDIUM );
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
    DefaultCamera( 30, -38, 24 );
    ChangeTarget( 0, 0, 2 );
  }
}
