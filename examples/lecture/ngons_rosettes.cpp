// ngons_rosettes: regular n-gons, the 7-gon's offspring (stellation and 7-rosette), and the golden
// 5-rosette (lecture 3.4.1, 3.4.2, Fig. 3.25, Ex. 3.4.1).
#include "opengeom.h"

Canvas Cv( 640, 480 );

void Scene::Init( )
{
  Cv.setWindow( -16, 16, -12, 12 );
  Cv.setViewport( 0, 640, 0, 480 );
}

void Scene::Draw( )
{
  // n-gons from 3 to 8 along the top
  for ( int n = 3; n <= 8; n++ )
  {
    Cv.setColor( Blue );
    Cv.ngon( n, -13.5 + 5.2 * ( n - 3 ), 8, 2.2, 90 );
  }
  // the 7-gon, its stellation {7/2} and {7/3}, and the 7-rosette
  Cv.setColor( Black );
  Cv.ngon( 7, -11, -1, 4, 90 );
  Cv.setColor( Red );
  Cv.stellation( 7, 2, -11, -1, 4, 90 );
  Cv.setColor( Green );
  Cv.stellation( 7, 3, 0, -1, 4, 90 );
  Cv.setColor( Magenta );
  Cv.rosette( 7, 11, -1, 4, 90 );
  // the golden 5-rosette: its diagonals cut each other in the golden ratio
  Cv.setColor( DarkYellow );
  Cv.setLineWidth( MEDIUM );
  Cv.rosette( 5, 0, -8.5, 3.2, 90 );
  Cv.setLineWidth( THIN );
  PrintString( Black, 10, 458, "n-gons, stellations {7/2} {7/3}, 7-rosette, golden 5-rosette" );  // above the n-gons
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
    xyCoordinates( 0, 640, 0, 480 );
}
