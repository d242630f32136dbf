// curvature_lines: the lines of curvature of a triaxial ellipsoid, traced from the principal
// directions (red: the family of the larger curvature, blue: the other); they run into its four
// umbilics (black), where both curvatures agree, at x = ±a √((a²−b²)/(a²−c²)),
// z = ±c √((b²−c²)/(a²−c²)) in the plane y = 0.
#include "opengeom.h"

const Real A = 7, B = 5, C = 3;
Ellipsoid Surf;
std::vector<SurfacePath> Lines1, Lines2;

void Scene::Init( )
{
  Surf.Def( Yellow, A, B, C, 60, 120 );
  Lines1.clear( );
  Lines2.clear( );
  for ( int i = 0; i < 14; i++ )
  {
    // seeds on the meridian v = 0.35 and the parallel u = 0.15, both ways from each
    P2d seed1( -1.45 + 2.9 * ( i + 0.5 ) / 14, 0.35 );
    P2d seed2( 0.15, 2 * PI * ( i + 0.5 ) / 14 );
    for ( int sign = -1; sign <= 1; sign += 2 )
    {
      Lines1.push_back( Surf.CurvatureLine( seed2, 1, sign * 30, 1e-8 ) );
      Lines2.push_back( Surf.CurvatureLine( seed1, 2, sign * 30, 1e-8 ) );
    }
  }
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.Contour( Black, MEDIUM );
  for ( size_t i = 0; i < Lines1.size( ); i++ )
    Lines1[i].Draw( Red, MEDIUM );
  for ( size_t i = 0; i < Lines2.size( ); i++ )
    Lines2[i].Draw( Blue, MEDIUM );
  Real x = A * sqrt( ( A * A - B * B ) / ( A * A - C * C ) ), z = C * sqrt( ( B * B - C * C ) / ( A * A - C * C ) );
  for ( int i = -1; i <= 1; i += 2 )
    for ( int j = -1; j <= 1; j += 2 )
      P3d( i * x, 0, j * z ).Mark( Black, 0.25, 0.12 );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 14, 26, 16 );
    ParallelLight( 1, 2, 3 );
  }
}
