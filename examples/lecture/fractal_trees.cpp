// fractal_trees: the bush F → FF-[-F+F+F]+[+F-F-F] at 22°, plain, with random angles and lengths,
// and tapered (lecture "Fractal trees", "Adding randomness & tapering to trees"). Each bush's
// window is found from its extent (the lecture's automatic window), all three of one size, so that
// no branch is clipped at a viewport's edge.
#include "opengeom.h"

Canvas Cv( 640, 480 );
LSystem Bush( "F", 22 );
RandNum Rnd;
const int Generations = 4;

void Scene::Init( )
{
  Bush.AddRule( 'F', "FF-[-F+F+F]+[+F-F-F]" );
  Rnd.Def( -1, 1 );
}

void Scene::Draw( )
{
  TurtleOptions options[3];
  options[0].step = 3.0;
  options[0].width = THIN;
  options[1] = options[0];
  options[1].angle_jitter = 10;
  options[1].length_jitter = 0.3;
  options[2] = options[1];
  options[2].width = 5;
  options[2].taper = 0.62;
  options[2].min_width = 0.6;
  const Color col[3] = { DarkGreen, Green, Brown };
  // the same random trees in every frame: each bush restarts its numbers from its own seed
  const std::uint64_t seed = RandomSeed( );

  // the windows: the extent of each bush, with the very random numbers its drawing takes; one
  // size for all three (the largest bush with a margin, in the viewports' aspect), each centred
  // on its bush
  RealRect e[3];
  const Real aspect = 213 / 420.0;
  Real height = 0, bottom = 0;
  for ( int k = 0; k < 3; k++ )
  {
    Rnd.Seed( seed + k );
    e[k] = Extent( Bush.Points( P2d( 0, 0 ), 90, Generations, options[k], &Rnd ) );
    height = fmax( height, fmax( e[k].Height( ), e[k].Width( ) / aspect ) );
    bottom = fmin( bottom, e[k].b );
  }
  height *= 1.06;
  for ( int k = 0; k < 3; k++ )
  {
    const Real x = 0.5 * ( e[k].l + e[k].r ), b = bottom - 0.02 * height;
    Cv.setWindow( x - 0.5 * aspect * height, x + 0.5 * aspect * height, b, b + height );
    Cv.setViewport( 213.0 * k, 213.0 * ( k + 1 ), 0, 420 );
    Cv.moveTo( 0, 0 );
    Cv.turnTo( 90 );
    Cv.setColor( col[k] );
    Rnd.Seed( seed + k );
    Bush.Draw( Cv, Generations, options[k], &Rnd );
  }
  PrintString( Black, 10, 460, "bush, order %d: plain, random, random and tapered", Generations );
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
