// menger_sponge: the Menger sponge of depth 3 — the cube minus three copies of a Sierpinski carpet
// of square bars, the copies turned by 90° — built as Manifold's sample builds it: 8000 small
// cubes, genus 1409, coplanar faces everywhere, which exact constructions keep valid (handbook
// chapter 4; timing in bench/README.md).
#include "opengeom.h"

Solid Sponge;

// The bars through the holes of the carpet of the given depth, centred at ( x, y ), size w / 3.
void Holes( Solid &holes, Real w, Real x, Real y, int depth, int max_depth )
{
  w /= 3;
  Box bar;
  bar.Def( Orange, P3d( x - w / 2, y - w / 2, -0.5 ), P3d( x + w / 2, y + w / 2, 0.5 ) );
  Solid s;
  s.Def( Orange, bar );
  holes += s;
  if ( depth == max_depth )
    return;
  const Real offset[ 8 ][ 2 ] = { { -w, -w }, { -w, 0 }, { -w, w }, { 0, w }, { w, w }, { w, 0 }, { w, -w }, { 0, -w } };
  for ( int k = 0; k < 8; k++ )
    Holes( holes, w, x + offset[ k ][ 0 ], y + offset[ k ][ 1 ], depth + 1, max_depth );
}

void Scene::Init( )
{
  Box cube;
  cube.Def( LightGray, P3d( -0.5, -0.5, -0.5 ), P3d( 0.5, 0.5, 0.5 ) );
  Sponge.Def( LightGray, cube );
  Solid holes;
  Holes( holes, 1, 0, 0, 1, 3 );
  Sponge -= holes;
  Sponge -= Solid( holes ).Rotate( Yaxis, 90 );
  Sponge -= Solid( holes ).Rotate( Xaxis, 90 );
  Sponge.Scale( 8 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 20, 14, 12 );
    ZoomIn( 0.85 );
    ParallelLight( 3, 2, 4 );
  }
  else
    RotateHorizontally( 1.5 );
}

void Scene::Draw( )
{
  Sponge.ShadeWithContour( DarkGray, THIN, FLAT );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
