// klein_bottle: the Klein bottle, a closed surface with one side only, shown as the classical
// bottle that passes through itself; a picture of stripes laid on it by its parameters, and its
// parameter lines. The camera turns round it.
#include "opengeom.h"

KleinBottle Bottle;
TextureMap Stripes;

void Scene::Init( )
{
  Bottle.Def( Yellow, 2.5, 160, 48 );
  // a 64 × 64 picture: warm stripes across u, a light band along v
  std::vector<unsigned char> rgba( 64 * 64 * 4 );
  for ( int y = 0; y < 64; y++ )
    for ( int x = 0; x < 64; x++ )
    {
      unsigned char *p = &rgba[( y * 64 + x ) * 4];
      bool stripe = ( x / 4 ) % 2 == 0;
      bool band = y > 28 && y < 36;
      p[0] = band ? 250 : ( stripe ? 230 : 250 );
      p[1] = band ? 250 : ( stripe ? 120 : 200 );
      p[2] = band ? 250 : ( stripe ? 40 : 80 );
      p[3] = 255;
    }
  Stripes.Def( 64, 64, rgba );
  AllowRestart( );
}

void Scene::Draw( )
{
  Bottle.ShadeWithTexture( Stripes, SMOOTH, REFLECTING );
  Bottle.Contour( Black, MEDIUM );
}

void Scene::Animate( )
{
  TheCamera.RotateHorizontally( 1 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // The bottle lies along y from 0 to 10.5: the camera looks at its middle from the same
    // direction as before, near enough that it fills the picture as it turns.
    DefaultCamera( 17.6, 14.4, 4.6 );
    ChangeTarget( 0.4, 5.3, 0 );
    ParallelLight( 1, 2, 3 );
  }
}
