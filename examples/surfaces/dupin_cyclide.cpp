// dupin_cyclide: Dupin's ring cyclide, the image of a torus under an inversion: all its lines of
// curvature are circles — they are its parameter lines, drawn here (red and blue) — and it is
// the envelope of two one-parameter families of spheres. A checkered picture laid on it by its
// parameters shows the net of curvature lines.
#include "opengeom.h"

DupinCyclide Cyclide;
TextureMap Checks;

void Scene::Init( )
{
  Cyclide.Def( Yellow, 6, 2, 4, 96, 48 );
  std::vector<unsigned char> rgba( 32 * 16 * 4 );
  for ( int y = 0; y < 16; y++ )
    for ( int x = 0; x < 32; x++ )
    {
      unsigned char *p = &rgba[( y * 32 + x ) * 4];
      bool dark = ( x / 2 + y / 2 ) % 2 == 0;
      p[0] = dark ? 240 : 255;
      p[1] = dark ? 190 : 245;
      p[2] = dark ? 60 : 200;
      p[3] = 255;
    }
  Checks.Def( 32, 16, rgba );
  AllowRestart( );
}

void Scene::Draw( )
{
  Cyclide.ShadeWithTexture( Checks, SMOOTH, REFLECTING );
  Cyclide.Contour( Black, MEDIUM );
  for ( int i = 0; i < 8; i++ )
  {
    Cyclide.ULine( Red, 2 * PI * i / 8, MEDIUM );
    Cyclide.VLine( Blue, 2 * PI * i / 8, MEDIUM );
  }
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
    // The cyclide spans x from -12 to 8: the camera turns about its middle, so that it stays in
    // the picture on every side.
    DefaultCamera( 19.2, 25.4, 18.5 );
    ChangeTarget( -2, 0, -0.6 );
    ParallelLight( 1, 2, 3 );
  }
}
