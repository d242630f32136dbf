// boolean_operations: the table of Boolean operations on a cube and a sphere — the two operands,
// behind, and in front, from left to right, their union, their intersection, the cube minus the
// sphere and the sphere minus the cube — each face in the colour of the solid it came from
// (handbook chapter 4: general solids by means of Boolean operations).
#include "opengeom.h"

Box CubeShape;
Sphere Ball;
Solid A, B;
Solid Table[ 4 ];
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
  // The sphere's cut faces the back, lower left: turned by a half turn so that it faces the eye.
  const V3d to_cut = V3d( -1, 1, -1 ).Normalized( ), to_eye = V3d( 4, -28, 12 ).Normalized( );
  Table[ 3 ].Rotate( StrL3d( P3d( 0.7, -0.7, 0.7 ), to_cut + to_eye ), 180 );
  // Side by side along x; the operands themselves stand behind.
  for ( int i = 0; i < 4; i++ )
    Table[ i ].Translate( ( i - 1.5 ) * Gap, 0, 0 );
  A.Translate( -Gap / 2, 5, 0 );
  B.Translate( Gap / 2, 5, 0 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 4, -28, 12 );
    ZoomIn( 1.3 );
    ParallelLight( 1, -3, 4 );
  }
}

void Scene::Draw( )
{
  A.ShadeWithContour( Black, THIN );
  B.ShadeWithContour( Black, THIN );
  for ( int i = 0; i < 4; i++ )
    Table[ i ].ShadeWithContour( Black, MEDIUM );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
