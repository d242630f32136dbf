// spheres_262k: two intersecting spheres of 131,406 triangles each (182 × 364 grid points),
// smooth — the third figure of bench/compare_vector3d, depth-sorted by Sketch in the same run.
#include "opengeom.h"
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }

Sphere A, B;

void Scene::Init( )
{
  A.Def( Orange, P3d( -0.6, 0, 0 ), 1, 182 );
  B.Def( LightBlue, P3d( 0.6, 0, 0 ), 1, 182 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 3, 5, 3 );
  }
}

void Scene::Draw( )
{
  A.Shade( SMOOTH );
  B.Shade( SMOOTH );
}
