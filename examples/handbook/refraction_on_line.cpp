// refraction_on_line: a pencil of rays refracted at a line; the diacaustic is the evolute of a
// characteristic conic, to which all refracted rays are normal (handbook 2.7, Example 2.43, Figure 2.68).
#include "opengeom.h"

const P2d Eye( 0, -2 );
const StrL2d RefrLine( P2d( Eye.x, Eye.y - 3 ), V2d( 1, 0 ) );
const Real E = RefrLine.Distance( Eye ), Tmax = 5;

PulsingReal IOR;
Conic CharConic;
Rect2d Water;

class MyDiacaustic: public ClassCurve2d
{
public:
  StrL2d Tangent( Real t )
  {
    StrL2d s( Eye, V2d( cos( t ), sin( t ) ) );
    if ( s.Refract( RefrLine, IOR( ), s ) == 2 )
      return s;
    else
      return RefrLine; // dummy
  }
};
MyDiacaustic Diacaustic;

void DrawLineCongruence( Real t0, Real t1, Color col1, Color col2, int n, Real ior )
{
  const Real delta = ( t1 - t0 ) / ( n - 1 );
  P2d P;
  StrL2d r;
  Real t;
  int i;
  for ( i = 0, t = t0; i < n; i++, t += delta )
  {
    P = RefrLine.InBetweenPoint( t );
    Essential( true );  // the pencil up to the refracting line; the refracted rays run on
    StraightLine2d( col1, Eye, P, THIN );
    Essential( false );
    r.Def( Eye, P );
    int k = r.Refract( RefrLine, ior, r );
    if ( k == 2 )
      r.Draw( col2, -20, 5, THIN );
    else if ( k == 1 )
      r.Draw( col2, 0, 10, THIN );
  }
}

void Scene::Init( )
{
  IOR.Def( 0.6, 0.004, 0.5, 2.0, HARMONIC );
  Water.Def( LightBlue, 30, 12, FILLED );
  Water.Translate( -15, Eye.y - 3 - 12 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Water.Shade( );
  // If IOR < 1 we draw only the lines that are not reflected totally.
  Real t1, alpha_max;
  if ( IOR( ) < 1 )
  {
    alpha_max = asin( IOR( ) );
    t1 = E * tan( alpha_max );
  }
  else
  {
    alpha_max = PI_2;
    t1 = Tmax;
  }
  Real t0 = -t1;
  DrawLineCongruence( t0 * 0.999, t1 * 0.999, Black, DarkGray, 20, IOR( ) );

  // compute and draw the diacaustic; for IOR < 1 it is the evolute of an ellipse and lies in
  // the picture with it, for IOR > 1 that of a hyperbola, and both run off to infinity
  Essential( IOR( ) < 1 );
  Diacaustic.Def( Red, 50, -alpha_max - PI_2 + 0.01, alpha_max - PI_2 - 0.01 );
  Diacaustic.Draw( THICK, 100 );

  // the characteristic conic: foci Eye and its mirror image F, main semi-axis E / IOR
  if ( fabs( IOR( ) - 1 ) > 0.05 )
  {
    P2d F = Eye;
    F.Reflect( RefrLine );
    P2d M = 0.5 * ( Eye + F );
    P2d P = M + E / IOR( ) * V2d( F, Eye ).Normalized( );
    CharConic.Def( Blue, 100, P, Eye, F, ( IOR( ) > 1 ? HYPERBOLA : ELLIPSE ) );
    CharConic.Draw( MEDIUM );
  }
  Essential( false );
  RefrLine.Draw( Black, -15, 15, MEDIUM );
  Essential( true );
  Eye.Mark( Red, 0.2, 0.1 );
  Essential( false );
  PrintString( Black, -9.0, 2.3, "index of refraction %.3f", IOR( ) );
}

void Scene::Animate( )
{
  IOR.Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // The eye and the pencil up to the line fill the window as far as the characteristic
    // ellipse of the smallest index 0.5 (y from -11 to 1) and the cusp of the diacaustic of the
    // largest index 2 (y = 1) allow.
    xyCoordinates( -8.5, 8.5, -10.5, 2.5 );
  }
}
