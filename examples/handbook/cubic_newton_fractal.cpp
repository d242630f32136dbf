// cubic_newton_fractal: where Newton's iteration for z³ − 1 = 0 leads (handbook 2.4, Example
// 2.27, Figure 2.40 left). Every pixel of the picture is a start value z0; it gets the colour of
// the root that the iteration z ← z − P(z)/P'(z) reaches (yellow, red, green as in the handbook),
// the darker the more steps that took, and stays white when MaxCount steps do not come close to a
// root. The three basins meet in a fractal: near the boundary of one, the other two are always
// close.
//
// The handbook marks pixel after pixel (z.MarkPixel( col )); here og_fractals iterates all pixels
// at once (vectorised, on every core) and the picture goes into the frame as one PixelImage. It
// covers what the frame's view shows, at the resolution of the picture the frame is drawn for
// (the output's --size, the window's drawing area), so a pixel of the fractal is a pixel of the
// picture. It is computed again only when the view or that size changes.
#include "opengeom.h"

Complex A, B, C, D;  // P(z) = A z³ + B z² + C z + D
const int MaxCount = 60;                // Newton steps at most
const Real Eps = 1e-6;                  // "sufficiently close": |z − root| < Eps
const Real X0 = -2.4, X1 = 2.4, Y0 = -1.8, Y1 = 1.8;  // the window [X0, X1] × [Y0, Y1]
const Color RootColor[3] = { Yellow, Red, Green };

PixelCanvas Canvas;  // fitted to the view and the picture's size in Draw
NewtonImage Basins;

// The colour of a start value that reached root k in n steps: the darker the more steps.
Color Shade( int k, int n )
{
  const Real f = 0.3 + 0.7 * pow( 0.9, n );
  const Color &c = RootColor[k];
  return Color( f * c.r, f * c.g, f * c.b );
}

// The point px, py reference pixels (1/720 of the picture's height) right of and below the top
// left corner of the window, which every picture shows (wider pictures show more beside it).
P2d Label( Real px, Real py )
{
  const Real unit = 1.1 * ( Y1 - Y0 ) / 720;  // the window's height plus the margins of 5 %
  return P2d( X0 + px * unit, Y1 - py * unit );
}

// A translucent white box with opposite corners P and Q.
void LabelBox( const P2d &P, const P2d &Q )
{
  P2d corner[4] = { P, P2d( Q.x, P.y ), Q, P2d( P.x, Q.y ) };
  Poly2d box;
  box.Def( Color( 1, 1, 1, 0.75 ), 4, corner, FILLED );
  box.Shade( );
}

void ComputeFractal( )
{
  NewtonParams p;
  p.coefficients = { { D.re, D.im }, { C.re, C.im }, { B.re, B.im }, { A.re, A.im } };
  p.x_min = Canvas.X1( );
  p.x_max = Canvas.X2( );
  p.y_min = Canvas.Y1( );
  p.y_max = Canvas.Y2( );
  p.width = Canvas.Width( );
  p.height = Canvas.Height( );
  p.max_iterations = MaxCount;
  p.tolerance = Eps;
  Basins = NewtonFractal( p );
  Color shades[3][MaxCount + 1];  // Shade( k, n ), computed once for every k and n
  for ( int k = 0; k < 3; k++ )
    for ( int n = 0; n <= MaxCount; n++ )
      shades[k][n] = Shade( k, n );
  const int width = Canvas.Width( ), height = Canvas.Height( );
  for ( int j = 0; j < height; j++ )
    for ( int i = 0; i < width; i++ )
    {
      const int k = Basins.root_index[j * width + i];
      Canvas.Set( i, j, k < 0 ? White : shades[k][Basins.iterations[j * width + i]] );
    }
}

void Scene::Init( )
{
  A.Def( 1, 0 );
  B.Def( 0, 0 );
  C.Def( 0, 0 );
  D.Def( -1, 0 );
  if ( A.Abs( ) < 1e-7 )
    SafeExit( "Not a cubic equation!" );
}

void Scene::Draw( )
{
  if ( Canvas.Fit( ) )  // a new view or picture size: compute the picture for it
    ComputeFractal( );
  Canvas.Draw( );
  for ( const auto &root : Basins.roots )
    P2d( root.real( ), root.imag( ) ).Mark( Black, 0.05, 0.025 );
  // the labels on a pale box, drawn after the picture and so over it
  LabelBox( Label( 8, 8 ), Label( 360, 64 ) );
  const P2d t1 = Label( 16, 30 ), t2 = Label( 16, 54 );
  PrintString( Black, t1.x, t1.y, "Newton's iteration for z³ − 1 = 0" );
  PrintString( Black, t2.x, t2.y, "%d × %d start values, at most %d steps", Canvas.Width( ), Canvas.Height( ), MaxCount );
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
