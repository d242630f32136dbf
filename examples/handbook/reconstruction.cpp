// reconstruction: one image does not determine the object (handbook 3.2, Example 3.5). The first
// frame shows what anyone takes for a cube; it is three squares far apart, each moved along the
// direction of the normal projection, which does not change its image. Turning the camera (the
// animation) shows what is really there. (The handbook's text breaks off here; the mathematics
// of the example — a parallel projection forgets the moves along its rays — is what is shown.)
#include "opengeom.h"

const V3d ViewDir( 1, 1, 1 );
const Real A = 5;  // side of the seeming cube
Poly3d Square[3];
const Color Col[3] = { Red, Green, Blue };

void Scene::Init( )
{
  // The three faces x = A, y = A, z = A of the cube [0, A]³ that face the eye ( 1, 1, 1 )...
  P3d corners[3][4] = {
    { P3d( A, 0, 0 ), P3d( A, A, 0 ), P3d( A, A, A ), P3d( A, 0, A ) },
    { P3d( 0, A, 0 ), P3d( 0, A, A ), P3d( A, A, A ), P3d( A, A, 0 ) },
    { P3d( 0, 0, A ), P3d( A, 0, A ), P3d( A, A, A ), P3d( 0, A, A ) } };
  // ...each moved along the projection rays by a different amount.
  const Real shift[3] = { 6, -5, 0 };
  for ( int i = 0; i < 3; i++ )
  {
    Square[i].Def( Col[i], 4 );
    for ( int k = 1; k <= 4; k++ )
      Square[i][k] = corners[i][k - 1] + shift[i] * ViewDir.Normalized( ) - V3d( A / 2, A / 2, A / 2 );
  }
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 20 * ViewDir.x, 20 * ViewDir.y, 20 * ViewDir.z );
    ParallelLight( 0.3, 0.5, 1 );
  }
}

void Scene::Draw( )
{
  for ( int i = 0; i < 3; i++ )
    Square[i].ShadeWithContour( Black, MEDIUM );
}

void Scene::Animate( )
{
  // a quarter turn about the vertical, then back
  int f = ( FrameNum( ) - 1 ) % 180;
  TheCamera.RotateHorizontally( f < 90 ? 1 : -1 );
}

void Scene::CleanUp( )
{
}
