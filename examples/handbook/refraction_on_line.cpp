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
    StraightLine2d( col1, Eye, P, THIN );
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

  // compute and draw the diacaustic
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
  RefrLine.Draw( Black, -15, 15, MEDIUM );
  Eye.Mark( Red, 0.2, 0.1 );
  PrintString( Black, -11.5, 7, "index of refraction %.3f", IOR( ) );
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
    xyCoordinates( -12.0, 12.0, -12.0, 8.0 );
  }
}
