// desargues: Desargues' theorem — if the lines AA1, BB1, CC1 joining corresponding vertices of two
// triangles meet in a point Z, the corresponding sides meet in three points of one line, the axis
// of the perspectivity. The centre moves; the three points stay collinear (handbook 5.2).
#include "opengeom.h"

P2d T[ 3 ];
Real Phi;

void Scene::Init( )
{
  T[ 0 ]( 2.8, 1.3 ); T[ 1 ]( -5.3, 3.5 ); T[ 2 ]( -4.2, -3.5 );
  Phi = 0;
  AllowRestart( );
}

// A vertex's name outside its triangle, away from the centroid, so that the names of two
// triangles that come close do not run into each other.
void LabelOutside( const std::array< P2d, 3 > &t, int i, const Color &col, const char *text )
{
  const P2d G = ( 1.0 / 3 ) * ( t[ 0 ] + t[ 1 ] + t[ 2 ] );
  V2d out = t[ i ] - G;
  out.Normalize( );
  t[ i ].AttachString( col, 0.9 * out.x - 0.35, 0.9 * out.y - 0.3, text );
}

void Scene::Draw( )
{
  const P2d Z( -15.8 + 4 * cos( Arc( Phi ) ), 4.4 + sin( Arc( Phi ) ) );
  DesarguesConfiguration D;
  D.Def( Z, T, 0.58, 0.36 + 0.1 * sin( Arc( 2 * Phi ) ), 0.7 );
  D.Draw( Blue, Red, DarkGreen, THICK );
  const std::array<std::optional<P2d>, 3> S = D.AxisPoints( );
  const char *name[3] = { "AB, A1B1", "BC, B1C1", "CA, C1A1" };
  for ( int i = 0; i < 3; i++ )
    if ( S[ i ] )
    {
      S[ i ]->Mark( DarkGreen, 0.3, 0.15 );
      S[ i ]->AttachString( DarkGreen, 0.3, 0.5, name[ i ] );
    }
  Z.Mark( Black, 0.3, 0.15 );
  Z.AttachString( Black, 0.4, 0.4, "Z" );
  const char *vertex[3] = { "A", "B", "C" }, *vertex1[3] = { "A1", "B1", "C1" };
  for ( int i = 0; i < 3; i++ )
  {
    D.Triangle1( )[ i ].Mark( Blue, 0.2, 0.1 );
    D.Triangle2( )[ i ].Mark( Red, 0.2, 0.1 );
    LabelOutside( D.Triangle1( ), i, Blue, vertex[ i ] );
    LabelOutside( D.Triangle2( ), i, Red, vertex1[ i ] );
  }
  // how far the third point is from the line of the other two
  if ( S[ 0 ] && S[ 1 ] && S[ 2 ] )
  {
    StrL2d axis( *S[ 0 ], *S[ 1 ] );
    PrintString( DarkGreen, -19, 9.2, "distance of the third point from the line of the other two: %.1e", axis.Distance( *S[ 2 ] ) );
  }
  PrintString( Black, -19, 10.5, "Desargues: in perspective from a point, in perspective from a line" );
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
    xyCoordinates( -20.0, 20.0, -12.0, 12.0 );
  }
}
