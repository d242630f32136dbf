// mandelbrot_set2: the handbook's "beautiful alternative visualization" of the Mandelbrot set
// (handbook 2.4, Example 2.28, Figure 2.41 right), and a zoom into its boundary, one level a
// frame. The points outside M are painted by the number n of iterations of f(z) = z² + c after
// which f(f(…f(0))) leaves the disc |z| ≤ 2, with the handbook's colours Col[n % 5] (white,
// yellow, green, blue, red), so that the bands of equal escape time show. (The handbook paints
// M itself white, like the first band; here it is black, so that it stays visible in the zoom.)
//
// Frame 1 shows the whole set. Each further frame enlarges 1.5 times about the Misiurewicz point
// c₀ ≈ −0.1011 + 0.9563i, a point of the boundary where the orbit of 0 lands on a fixed point
// after three steps (f³(0) = −f⁴(0)); Init finds it to full precision by Newton's iteration.
// Around such a point M looks the same at every scale, so the zoom can go on for as long as
// doubles resolve it: frame 48 enlarges 1.5⁴⁷ ≈ 2·10⁸ times.
//
// The picture always fills the same rectangle of the plane (the visible window) and shows the
// complex plane enlarged about c₀; og_fractals computes it anew each frame (vectorised, on every
// core), with more iterations the deeper the zoom, at the resolution of the picture the frame is
// drawn for (the output's --size, the window's drawing area).
#include "opengeom.h"

const int C = 5;
const Color Col[C] = { White, Yellow, Green, Blue, Red };
const int Levels = 48;                 // frames of the zoom; then it starts again
const Real Factor = 1.5;               // enlargement from one frame to the next
const Real X0 = -2.25, X1 = 0.75, Y0 = -1.35, Y1 = 1.65;  // the window [X0, X1] × [Y0, Y1]

Complex Center;  // c₀, the point the zoom enlarges about
PixelCanvas Canvas;  // fitted to the view and the picture's size in Draw
int ComputedLevel = 0;

// The point px, py reference pixels (1/720 of the picture's height) right of and below the top
// left corner of the window, which every picture shows (wider pictures show more beside it).
P2d Label( Real px, Real py )
{
  const Real unit = 1.1 * ( Y1 - Y0 ) / 720;  // the window's height plus the margins of 5 %
  return P2d( X0 + px * unit, Y1 - py * unit );
}

// A translucent dark box with opposite corners P and Q.
void LabelBox( const P2d &P, const P2d &Q )
{
  P2d corner[4] = { P, P2d( Q.x, P.y ), Q, P2d( P.x, Q.y ) };
  Poly2d box;
  box.Def( Color( 0, 0, 0, 0.6f ), 4, corner, FILLED );
  box.Shade( );
}

// The Misiurewicz point near c: a root of g(c) = f³(0) + f⁴(0) by Newton's iteration, with the
// derivatives of the orbit, d/dc f^(k+1)(0) = 2 f^k(0) d/dc f^k(0) + 1.
Complex MisiurewiczPoint( Complex c )
{
  for ( int step = 0; step < 50; step++ )
  {
    Complex z( 0, 0 ), dz( 0, 0 ), z3, dz3;
    for ( int k = 1; k <= 4; k++ )
    {
      dz = Complex( 2, 0 ) * z * dz + Complex( 1, 0 );
      z = z * z + c;
      if ( k == 3 )
      {
        z3 = z;
        dz3 = dz;
      }
    }
    const Complex delta = ( z3 + z ) / ( dz3 + dz );
    c -= delta;
    if ( delta.Abs( ) < 1e-17 )
      break;
  }
  return c;
}

int MaxCount( int level )
{
  return 240 + 16 * level;
}

void ComputeLevel( int level )
{
  const Real zoom = pow( Factor, level - 1 );
  MandelbrotParams p;
  p.x_min = Center.re + ( Canvas.X1( ) - Center.re ) / zoom;
  p.x_max = Center.re + ( Canvas.X2( ) - Center.re ) / zoom;
  p.y_min = Center.im + ( Canvas.Y1( ) - Center.im ) / zoom;
  p.y_max = Center.im + ( Canvas.Y2( ) - Center.im ) / zoom;
  p.width = Canvas.Width( );
  p.height = Canvas.Height( );
  p.max_iterations = MaxCount( level );
  const EscapeImage image = Mandelbrot( p );
  for ( int j = 0; j < p.height; j++ )
    for ( int i = 0; i < p.width; i++ )
    {
      const int n = image.counts[j * p.width + i];
      Canvas.Set( i, j, n == p.max_iterations ? Black : Col[n % C] );
    }
  ComputedLevel = level;
}

void Scene::Init( )
{
  Center = MisiurewiczPoint( Complex( -0.1011, 0.9563 ) );
  ComputedLevel = 0;
}

void Scene::Draw( )
{
  const int level = ( FrameNum( ) - 1 ) % Levels + 1;
  if ( Canvas.Fit( ) || level != ComputedLevel )  // a new view, picture size or level
    ComputeLevel( level );
  Canvas.Draw( );
  const Real zoom = pow( Factor, level - 1 );
  LabelBox( Label( 8, 8 ), Label( 470, 88 ) );
  const P2d t1 = Label( 16, 30 ), t2 = Label( 16, 54 ), t3 = Label( 16, 78 );
  PrintString( PureWhite, t1.x, t1.y, "Mandelbrot set, level %d: enlarged %.3g times", level, zoom );
  PrintString( PureWhite, t2.x, t2.y, "about c₀ = %.14f %+.14fi", Center.re, Center.im );
  PrintString( PureWhite, t3.x, t3.y, "picture width %.3g, %d iterations at most", ( Canvas.X2( ) - Canvas.X1( ) ) / zoom,
               MaxCount( level ) );
  if ( level == 1 )
    P2d( Center.re, Center.im ).Mark( PureWhite, 0.03 );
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
