// cassini: Cassini's ovals |XF1|·|XF2| = a², from lemniscate to two ovals, drawn by marking the
// points of lines through the origin (handbook 2.1, Example 2.15, Figure 2.15).
#include "opengeom.h"

const Real E = 3.5;
const int PointNum = 1000;
const Real Thickness = 0.05;
PulsingReal A;

void Scene::Init( )
{
  // From the handbook's start near the lemniscate (a = e) first down to two ovals, then up to one
  // oval: between e/2 and 9e/5 two fifths of the time show two ovals (below e/2 they shrink into
  // the foci and all but vanish; above sqrt( 2 ) e the one oval is convex and only grows). The
  // handbook swings between ±5e/2; this range keeps every shape, and the window then frames the
  // lemniscate as large as the largest oval allows.
  A.Def( E - 0.059, -0.07, 0.5 * E, 1.8 * E, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  const Real E2 = E * E;
  const Real E4 = E2 * E2;
  const Real a = A.Next( );
  const Real a4 = a * a * a * a;
  Real phi, delta = 2 * PI / PointNum, c2, x, r, c, s;
  for ( phi = 0; phi <= 2 * PI; phi += delta )
  {
    c2 = cos( 2 * phi );
    x = E4 * c2 * c2 + a4 - E4;
    if ( x >= 0 )
    {
      x = sqrt( x );
      if ( E2 * c2 + x >= 0 )
      {
        r = sqrt( E2 * c2 + x );
        c = cos( phi ), s = sin( phi );
        P2d( r * c, r * s ).Mark( Red, Thickness );
        P2d( -r * c, -r * s ).Mark( Red, Thickness );
        r = E2 * c2 - x;
        if ( r >= 0 )
        {
          r = sqrt( r );
          P2d( r * c, r * s ).Mark( Red, Thickness );
          P2d( -r * c, -r * s ).Mark( Red, Thickness );
        }
      }
    }
  }
  // points of tangency of the tangents through the origin, where the marks are sparse
  const Real eps = 0.03 * a;
  if ( fabs( a ) < E )
  {
    x = 0.5 * asin( a * a / E2 );
    r = pow( E4 - a4, 0.25 ) - eps;
    for ( int i = 0; i < 3; i++, r += eps )
    {
      P2d P( r * cos( x ), r * sin( x ) );
      P.Mark( Red, Thickness );
      P.Reflect( Yaxis2d );
      P.Mark( Red, Thickness );
      P.Reflect( Xaxis2d );
      P.Mark( Red, Thickness );
      P.Reflect( Yaxis2d );
      P.Mark( Red, Thickness );
    }
  }
  P2d( -E, 0 ).Mark( Black, 0.2, 0.1 );
  P2d( E, 0 ).Mark( Black, 0.2, 0.1 );
  PrintString( Black, -7.8, 5.9, "a = %.3f, e = %.1f", fabs( a ), E );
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
    // the largest oval, a = 9e/5, spans ±7.2 × ±5.2
    xyCoordinates( -8.0, 8.0, -5.8, 5.8 );
  }
}
