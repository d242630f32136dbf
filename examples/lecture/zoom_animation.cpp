// zoom_animation: zooming in on a figure — the world window shrinks about a point frame by frame,
// and the lines leaving it are clipped (lecture 3.2, Ex. 3.2.5, 3.2.6).
#include "opengeom.h"

Canvas Cv( 640, 480 );
Real Zoom;

void Scene::Init( )
{
  Zoom = 1;
  Cv.setViewport( 0, 640, 0, 440 );  // the caption above the viewport, out of the clipped lines' way
  AllowRestart( );
}

void Scene::Draw( )
{
  const RealRect world = { -4, 4, -2.75, 2.75 };  // the viewport's aspect
  RealRect w = ZoomPan( world, Zoom, 0.5 * ( 1 - 1 / Zoom ), 0.3 * ( 1 - 1 / Zoom ) );
  Cv.setWindow( w.l, w.r, w.b, w.t );
  // a hexagon swirl: nested, turned hexagons
  for ( int i = 0; i < 40; i++ )
  {
    Cv.setColor( Mix( Blue, Red, i / 40.0f ) );
    Cv.ngon( 6, 0, 0, 3.0 * pow( 0.93, i ), 4.0 * i );
  }
  PrintString( Black, 10, 455, "zoom %.2f", Zoom );
}

void Scene::Animate( )
{
  Zoom *= 1.02;
  if ( Zoom > 20 )
    Zoom = 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( 0, 640, 0, 480 );
}
