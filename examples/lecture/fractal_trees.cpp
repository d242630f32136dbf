// fractal_trees: the bush F → FF-[-F+F+F]+[+F-F-F] at 22°, plain, with random angles and lengths,
// and tapered (lecture "Fractal trees", "Adding randomness & tapering to trees"). The three bushes
// share one window, the extent of all of them widened to the viewports' aspect (the lecture's
// automatic window), so that no branch is clipped at a viewport's edge.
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

  // the window: the extent of the three bushes, with the very random numbers their drawing takes
  RealRect w;
  for ( int k = 0; k < 3; k++ )
  {
    Rnd.Seed( seed + k );
    const RealRect e = Extent( Bush.Points( P2d( 0, 0 ), 90, Generations, options[k], &Rnd ) );
    w = k == 0 ? e : RealRect{ fmin( w.l, e.l ), fmax( w.r, e.r ), fmin( w.b, e.b ), fmax( w.t, e.t ) };
  }
  const Real aspect = 213 / 420.0, margin = 0.03 * w.Height( );
  w.l -= margin, w.r += margin, w.b -= margin, w.t += margin;
  const Real grow = aspect * w.Height( ) - w.Width( );  // > 0: the window must get wider
  if ( grow > 0 )
    w.l -= 0.5 * grow, w.r += 0.5 * grow;
  else
    w.t -= grow / aspect;  // taller, the roots staying at the bottom

  for ( int k = 0; k < 3; k++ )
  {
    Cv.setWindow( w.l, w.r, w.b, w.t );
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
