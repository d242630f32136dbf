// some_objects: a cube, a sphere, a cylinder of revolution (a prism of 40 sides), a tetrahedron
// and a torus on a round tray (handbook 3.1, Example 3.2, Figure 3.2).
#include "opengeom.h"
#include "torus.h" // needed for the class "Torus"

Torus T;
Sphere S;
Box B;
RegPrism Base;
RegPrism C;

// There is no class RegTetrahedron: a tetrahedron is a regular frustum of three sides whose top
// polygon has radius 0, with side : height = 1/sqrt(3) : sqrt(2/3) for base radius : height.
// (The listing's sqrt(2/3) would divide integers, giving 0; 2.0 / 3 is meant.)
class RegTetrahedron: public RegFrustum
{
public:
  void Def( Color c, Real side, const StrL3d &axis = Zaxis )
  {
    RegFrustum::Def( c, side / sqrt( 3 ), 0, side * sqrt( 2.0 / 3 ), 3, SOLID, axis );
  }
};

RegTetrahedron H;

void Scene::Init( )
{
  Base.Def( Gray, 9, 0.2, 100 );
  // regular prism of radius = 9, height = 0.2;
  // it has 100 sides, i.e., it approximates a cylindrical tray
  Base.Translate( 0, 0, -0.2 );

  C.Def( Magenta, 2, 4, 40 );
  // approximate a cylinder by a prism of 40 sides
  C.Translate( 0, -5.5, 0 );

  B.Def( Green, 4, 4, 4 ); // cube of side length 4
  B.Translate( -7, -2, 0 );

  S.Def( Orange, Origin, 2 ); // sphere of radius = 2, centered at origin
  S.Translate( 0, 0, 2 );

  T.Def( Blue, 20, 40, 2, 1 );
  // torus with 20 parallel circles and 40 meridian circles (radius = 1 );
  // the radius of the midcircle equals 2
  T.Translate( 6, 0, 1 );

  H.Def( Yellow, 6 ); // regular tetrahedron of side length = 6
  H.Translate( 0, 5, 0 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 28, 18, 12 );
    ParallelLight( 1, 2, 3 );
  }
}

void Scene::Draw( )
{
  Base.Shade( );
  C.Shade( );
  B.Shade( );
  S.Shade( SMOOTH, REFLECTING );
  T.Shade( SMOOTH, REFLECTING );
  H.Shade( );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
