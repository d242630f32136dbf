// moving_boolean: a sphere passes through a box and the difference is computed anew for every
// frame — about ten thousand triangles in each operand (handbook chapter 4; the Boolean operation
// runs at interactive speed: see bench/README.md).
#include "opengeom.h"

Solid Block, Ball;
PulsingReal Position;
const int Cells = 29;  // a face of the box in 29 × 29 squares: 10092 triangles

// The box [ -a, a ] × [ -b, b ] × [ -c, c ] with every face divided into n × n squares.
Solid TiledBox( const Color &col, Real a, Real b, Real c, int n )
{
  TriangleMesh mesh;
  const V3d half( a, b, c );
  for ( int axis = 0; axis < 3; axis++ )
    for ( int side = -1; side <= 1; side += 2 )
    {
      // Two directions u, v in the face with u × v along the outward normal.
      V3d normal( axis == 0 ? side : 0, axis == 1 ? side : 0, axis == 2 ? side : 0 );
      V3d u( axis == 1 ? 1 : 0, axis == 2 ? 1 : 0, axis == 0 ? 1 : 0 );
      V3d v = normal ^ u;
      auto first = mesh.vertices.size( );
      for ( int i = 0; i <= n; i++ )
        for ( int j = 0; j <= n; j++ )
        {
          V3d p = normal + ( 2.0 * i / n - 1 ) * u + ( 2.0 * j / n - 1 ) * v;
          mesh.vertices.push_back( P3d( p.x * half.x, p.y * half.y, p.z * half.z ) );
        }
      auto at = [ & ]( int i, int j ) { return std::uint32_t( first + i * ( n + 1 ) + j ); };
      for ( int i = 0; i < n; i++ )
        for ( int j = 0; j < n; j++ )
        {
          mesh.triangles.push_back( { at( i, j ), at( i + 1, j ), at( i + 1, j + 1 ) } );
          mesh.triangles.push_back( { at( i, j ), at( i + 1, j + 1 ), at( i, j + 1 ) } );
        }
    }
  Solid s;
  s.Def( col, mesh, "the tiled box" );
  return s;
}

void Scene::Init( )
{
  Block = TiledBox( LightGray, 3, 2, 1.5, Cells );
  Sphere sphere;
  sphere.Def( Orange, Origin, 1.6 );
  Ball.Def( Orange, sphere, MeshTolerance::Length( 0.0012 ) );
  Position.Def( -4.2, 0.07, -4.2, 4.2, HARMONIC );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 12, -18, 10 );
    ZoomIn( 1.3 );
    ParallelLight( 1, -2, 3 );
  }
}

void Scene::Draw( )
{
  Solid ball = Ball;
  ball.Translate( Position( ), 0.4 * Position( ), 0.6 );
  Solid rest = Block - ball;
  rest.ShadeWithContour( Black, MEDIUM );
  ball.Contour( Orange, THIN );  // where the sphere is, outside and inside the box
}

void Scene::Animate( )
{
  Position.Next( );
}

void Scene::CleanUp( )
{
}
