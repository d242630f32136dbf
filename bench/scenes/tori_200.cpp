// tori_200: two interlocking tori of 200 × 200 quads each (201 × 201 grid points), smooth — the
// second figure of bench/compare_vector3d, drawn by gnuplot's hidden3d in the same run.
#include "opengeom.h"
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }

Torus A, B;

void Scene::Init( )
{
  A.Def( Orange, Origin, 2, 0.6, 201, 201 );
  B.Def( LightBlue, Origin, 2, 0.6, 201, 201 );
  B.Rotate( Xaxis, 90 );
  B.Translate( 2, 0, 0 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 7, 9, 6 );
  }
}

void Scene::Draw( )
{
  A.Shade( SMOOTH );
  B.Shade( SMOOTH );
}
