// tribar: the impossible tribar — three boxes along the axes, seen along the line through two
// points E and T of different boxes whose images coincide (handbook 3.2, Example 3.4, Figures
// 3.7 and 3.8). In normal projection along ET the three bars seem to close into a triangle of
// right angles; the animation turns the camera and gives the trick away.
#include "opengeom.h"

const Real B = 1;  // cross section B × B
const Real H = 6;  // length of a bar
Box Bar[3];

void Scene::Init( )
{
  // Bar 1 along x, bar 2 along y from its start, bar 3 down along z from the end of bar 2
  // (Figure 3.8); E = ( H, B, 0 ) on bar 1 and T = ( 0, H - B, 2B - H ) on bar 3 look the same.
  Bar[0].Def( Yellow, P3d( 0, 0, 0 ), P3d( H, B, B ) );
  Bar[1].Def( Red, P3d( 0, B, 0 ), P3d( B, H, B ) );
  Bar[2].Def( Blue, P3d( 0, H - B, 2 * B - H ), P3d( B, H, 0 ) );
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // The listing's DefaultCamera( H, B, 0.5 * H ) with target ( 0, H - B, -H + 2B + 0.5H ):
    // the eye-target direction is E - T, the points of Figure 3.8, lifted by 0.5H.
    DefaultCamera( H, B, 0.5 * H );
    ChangeTarget( 0, H - B, -H + 2 * B + 0.5 * H );
    ChangeFocus( 30 );
    SwitchToNormalProjection( );
    ParallelLight( 0.72, 0.35, 0.60 );
  }
}

void Scene::Draw( )
{
  for ( int i = 0; i < 3; i++ )
    Bar[i].Shade( );
}

void Scene::Animate( )
{
  TheCamera.RotateHorizontally( 1 );
}

void Scene::CleanUp( )
{
}
