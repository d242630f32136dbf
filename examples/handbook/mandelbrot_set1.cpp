// mandelbrot_set1: the Mandelbrot set M (handbook 2.4, Example 2.28, Figure 2.41 left): the
// points c of the plane for which the iterates f⁰(0) = 0, f¹(0), f²(0), … of f(z) = z² + c stay
// bounded. As in the handbook's listing, a point where MaxCount iterations do not leave the disc
// |z| ≤ 2 is taken to be in M and painted black (IsInSet); every other pixel stays white. The
// plain black set on white is the contrast to the colour bands of mandelbrot_set2.
//
// The handbook marks pixel after pixel (z.MarkPixel( Black )); here og_fractals iterates all
// pixels at once (vectorised, on every core) and the picture goes into the frame as one
// PixelImage. It covers what the frame's view shows, at the resolution of the picture the frame
// is drawn for (the output's --size, the window's drawing area), so a pixel of the set is a pixel
// of the picture. It is computed again only when the view or that size changes.
#include "opengeom.h"

const int MaxCount = 100;              // iterations at most (the handbook's MaxCount)
const Real X0 = -2.4, X1 = 1.4, Y0 = -1.85, Y1 = 1.85;  // the window [X0, X1] × [Y0, Y1]

PixelCanvas Canvas;  // fitted to the view and the picture's size in Draw

// The point px, py reference pixels (1/720 of the picture's height) right of and below the top
// left corner of the window, which every picture shows (wider pictures show more beside it).
P2d Label( Real px, Real py )
{
  const Real unit = 1.1 * ( Y1 - Y0 ) / 720;  // the window's height plus the margins of 5 %
  return P2d( X0 + px * unit, Y1 - py * unit );
}

// Black where the iteration stays bounded (count MaxCount), white elsewhere.
void ComputeSet( )
{
  MandelbrotParams p;
  p.x_min = Canvas.X1( );
  p.x_max = Canvas.X2( );
  p.y_min = Canvas.Y1( );
  p.y_max = Canvas.Y2( );
  p.width = Canvas.Width( );
  p.height = Canvas.Height( );
  p.max_iterations = MaxCount;
  const EscapeImage image = Mandelbrot( p );
  std::vector<std::uint8_t> rgba( 4 * image.counts.size( ), 255 );  // opaque white
  for ( std::size_t k = 0; k < image.counts.size( ); k++ )
    if ( image.counts[k] == MaxCount )
      rgba[4 * k] = rgba[4 * k + 1] = rgba[4 * k + 2] = 0;
  Canvas.SetPixels( std::move( rgba ) );
}

void Scene::Init( )
{
}

void Scene::Draw( )
{
  if ( Canvas.Fit( ) )  // a new view or picture size: compute the picture for it
    ComputeSet( );
  Canvas.Draw( );
  const P2d t1 = Label( 16, 30 ), t2 = Label( 16, 54 );
  PrintString( Black, t1.x, t1.y, "The Mandelbrot set: c for which 0, f(0), f(f(0)), … stay bounded, f(z) = z² + c" );
  PrintString( Black, t2.x, t2.y, "black: %d iterations stay in |z| ≤ 2 (%d × %d points)", MaxCount, Canvas.Width( ),
               Canvas.Height( ) );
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
  {
    xyCoordinates( X0, X1, Y0, Y1 );
  }
}
