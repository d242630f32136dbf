// boolean_operations: the table of Boolean operations on a cube and a sphere — the two operands,
// their union, their intersection and both differences — each face in the colour of the solid it
// came from (handbook chapter 4: general solids by means of Boolean operations).
#include "opengeom.h"

Box CubeShape;
Sphere Ball;
Solid A, B;
Solid Table[ 5 ];
const Real Gap = 4.2;

void Scene::Init( )
{
  CubeShape.Def( Red, P3d( -1, -1, -1 ), P3d( 1, 1, 1 ) );
  A.Def( Red, CubeShape );
  Ball.Def( Blue, P3d( 0.7, -0.7, 0.7 ), 1.2 );
  B.Def( Blue, Ball, MeshTolerance::Length( 0.004 ) );

  Table[ 0 ] = A + B;  // union
  Table[ 1 ] = A * B;  // intersection
  Table[ 2 ] = A - B;  // the cube minus the sphere
  Table[ 3 ] = B - A;  // the sphere minus the cube
  Table[ 4 ] = A.Union( B ).Difference( A.Intersection( B ) );  // symmetric difference
  // Side by side along x; the operands themselves stand in front.
  for ( int i = 0; i < 5; i++ )
    Table[ i ].Translate( ( i - 2 ) * Gap, 0, 0 );
  A.Translate( -Gap / 2 - 1.3, -6, 0 );
  B.Translate( Gap / 2 + 1.3, -6, 0 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 6, -28, 14 );
    ZoomIn( 1.1 );
    ParallelLight( 1, -3, 4 );
  }
}

void Scene::Draw( )
{
  A.ShadeWithContour( Black, THIN );
  B.ShadeWithContour( Black, THIN );
  for ( int i = 0; i < 5; i++ )
    Table[ i ].ShadeWithContour( Black, MEDIUM );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
