// torus: the peer figure torus.asy — the torus R = 2, r = 0.7 as a parametric surface of 100 × 50
// patches (101 × 51 grid points), smooth and reflecting, seen from ( 6, 4, 3 ) — for the
// side-by-side benchmark (bench/compare_asymptote).
#include "opengeom.h"
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }

class TorusSurface: public ParamSurface
{
public:
  P3d SurfacePoint( Real u, Real v )
  {
    const Real R = 2, r = 0.7;
    return P3d( ( R + r * cos( v ) ) * cos( u ), ( R + r * cos( v ) ) * sin( u ), r * sin( v ) );
  }
};
TorusSurface T;

void Scene::Init( )
{
  T.Def( Orange, 101, 51, 0, 2 * PI, 0, 2 * PI );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 6, 4, 3 );
  }
}

void Scene::Draw( )
{
  T.Shade( SMOOTH, REFLECTING );
}
