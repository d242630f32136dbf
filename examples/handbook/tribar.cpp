// tribar: the impossible tribar — three boxes along the axes, seen in normal projection along the
// line through two points E and T of different boxes whose images coincide (handbook 3.2,
// Example 3.4, Figures 3.7 and 3.8). The animation turns the camera and gives the trick away.
//
// The listing is only partly legible (DefaultCamera( H, B, 0.5H ), ChangeTarget( 0, H - B, ... )),
// so the view follows the mathematics instead: bar 1 runs along x, bar 2 along y from its start,
// bar 3 down along z from the end of bar 2. The last B-cube of bar 1 and the lowest B-cube of
// bar 3 differ by (H - B)·(1, -1, 1); seen along that direction they have the same image, and bar
// 1's cube, nearer to the eye, hides bar 3's: the bars seem to close into a triangle.
#include "opengeom.h"

const Real B = 1;  // cross section B × B
const Real H = 6;  // length of a bar
Box Bar[3];

void Scene::Init( )
{
  // One colour: faces of equal direction get equal shades, so no seam shows where bar 1's end
  // face continues the front face of bar 3.
  Bar[0].Def( Yellow, P3d( 0, 0, 0 ), P3d( H, B, B ) );
  Bar[1].Def( Yellow, P3d( 0, B, 0 ), P3d( B, H, B ) );
  Bar[2].Def( Yellow, P3d( 0, H - B, B - H ), P3d( B, H, 0 ) );
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // E = ( H, B, 0 ) on bar 1 and T = ( B, H, B - H ) on bar 3: looking along TE (from E's
    // side), aimed at the middle of the seeming triangle (the mean of its three corner cubes).
    // In normal projection the target may move along TE without changing the picture: it goes to
    // the point of that line nearest to the centre of the three bars, about which the camera turns
    // in the animation, so that the bars stay in the picture from every side.
    const P3d E( H, B, 0 ), T( B, H, B - H ), Middle( ( H + 0.5 * B ) / 3, ( H + 0.5 * B ) / 3, 0.5 * B );
    const P3d Centre( 0.5 * H, 0.5 * H, 0.5 * ( B - H ) + 0.5 * B );
    V3d u = E - T;
    u.Normalize( );
    const P3d target = Middle + ( ( Centre - Middle ) * u ) * u;
    const P3d eye = target + 1.5 * ( E - T );
    DefaultCamera( eye.x, eye.y, eye.z );
    ChangeTarget( target.x, target.y, target.z );
    ChangeFocus( 24 );  // room for the bars as the camera turns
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
