// rainbow (also refraction_on_circle): a sun ray refracted into a drop of water, reflected
// inside and refracted out again, for seven colours; the outgoing angle peaks near 42°
// (handbook 2.7, Example 2.44, Figures 2.69, 2.70).
#include "opengeom.h"

Circ2d Circle;
const P2d L1( 20, 2.5 );
StrL2d Line1, Line2, Line3;
PulsingReal Phi;

int RefractOnCircle( const StrL2d &r, const Circ2d &circ, Real ior, StrL2d &refr_line )
{
  P2d S1, S2;
  if ( !circ.SectionWithStraightLine( r, S1, S2 ) )
  {
    refr_line = r;
    return 0;
  }
  else
  {
    if ( r.GetParameter( S1 ) > r.GetParameter( S2 ) )
    {
      P2d tmp;
      SwapElements( S1, S2, tmp );
    }
    StrL2d tangent;
    if ( fabs( r.GetParameter( S1 ) ) < 1e-3 )
      tangent = circ.GetTangent( S2 );
    else
      tangent = circ.GetTangent( S1 );
    return r.Refract( tangent, ior, refr_line );
  }
}

void Scene::Init( )
{
  const Real rad = 5;
  const P2d center( 0, 0 );
  Circle.Def( Black, center, rad, EMPTY );
  Real phi = asin( rad / L1.Distance( center ) );
  phi *= -1.001;
  Phi.Def( -PI, phi / 800, -PI - phi, -PI + phi, HARMONIC );
  ScaleLetters( 0.7, 1 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Line1.Def( L1, V2d( cos( Phi( ) ), sin( Phi( ) ) ) );
  StrL2d normal;
  Real delta = 0.0018;
  int j;
  Real ior = 0.75 - 1.2 * delta;
  Color col[7] = { DarkMagenta, LightBlue, LightCyan, LightGreen, Yellow, Orange, Red };
  P2d End[2];
  char Angle[2][16];
  Boolean Printed[2] = { false, false };
  // seven colors of the rainbow
  for ( j = 0; j < 7; j++ )
  {
    if ( RefractOnCircle( Line1, Circle, 1 / ior, Line2 ) )
    {
      P2d P = Line1 * Line2;
      if ( j == 0 )
      {
        // mark incoming ray
        normal.Def( P, V2d( P - Circle.GetCenter( ) ) );
        P2d H = Line1.InBetweenPoint( Line1.GetParameter( P ) - 5 );
        DrawArrow2d( Black, H, P, 1, 0.2, FILLED, MEDIUM );
        StraightLine2d( Black, L1, H, MEDIUM );
      }
      if ( RefractOnCircle( Line2, Circle, ior, Line3 ) )
      {
        P = Line2 * Line3;
        P2d Q = Line2.GetPoint( );
        StraightLine2d( col[j], Q, P, MEDIUM );
        normal.Def( P, P2d( Circle.GetCenter( ) ) );
        P2d R = Q;
        R.Reflect( normal );
        StrL2d r( P, V2d( R - P ) );
        P2d S1, S2;
        Circle.SectionWithStraightLine( r, S1, S2 );
        if ( S1.Distance( R ) > S2.Distance( R ) )
        {
          // different way of swapping points
          P2d tmp;
          SwapElements( S1, S2, tmp );
        }
        StraightLine2d( col[j], R, S2, THIN );
        StrL2d s;
        if ( RefractOnCircle( r, Circle, ior, s ) )
        {
          s.Draw( col[j], 0, 5, THIN );
          if ( j == 0 || j == 6 ) // the angle of the outgoing ray, printed after the loop
          {
            End[j == 0 ? 0 : 1] = s.InBetweenPoint( 5 );
            sprintf( Angle[j == 0 ? 0 : 1], "%4.1f", -s.GetDir( ).PolarAngleInDeg( ) );
            Printed[j == 0 ? 0 : 1] = true;
          }
        }
      }
    }
    else
      Line1.Draw( Black, 0, 1000, MEDIUM );
    ior += delta;
  }
  Circle.Draw( MEDIUM );
  // the two angles beside the ends of their rays, one line apart however close the rays are
  if ( Printed[0] && Printed[1] )
  {
    const int hi = End[0].y > End[1].y ? 0 : 1, lo = 1 - hi;
    const Real y_hi = End[hi].y + 0.05, y_lo = fmin( End[lo].y - 0.1, y_hi - 0.8 );
    WriteNice( Black, Angle[hi], End[hi].x + 0.2, y_hi, 0, 0.6, 1, XYplane );
    WriteNice( Black, Angle[lo], End[lo].x + 0.2, y_lo, 0, 0.6, 1, XYplane );
  }
}

void Scene::Animate( )
{
  Phi.Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -10.0, 22.0, -10.0, 10.0 );
  }
}
