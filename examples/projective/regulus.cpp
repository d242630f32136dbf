// regulus: two projective point rows on skew lines l1 and l2 — three pairs of corresponding
// points (red, orange, magenta) fix the projectivity — join corresponding points by the lines of
// a regulus: one family of generators of a hyperboloid of one sheet, whose other family holds
// l1 and l2. Shaded: the part of the regulus between the carriers; thin: the generators X X'
// up to the planes z = ±7. The quadric's polarity: a point P, and the tangents from P that touch
// the hyperboloid along its polar plane (handbook 5.2, projective geometry in space).
#include "opengeom.h"

ProjScale3d Row1, Row2;
Projectivity3d Proj;
Regulus Strip;
QuadricPolarity Q;
Real Phi;

// The hyperboloid (x² + y² − z²) / 16 = 1 holds the lines l1: (4, s, −s) and l2: (−4, s, s);
// the generator of the other family at angle θ meets them at (4, 4τ, −4τ) and (−4, 4/τ, 4/τ),
// τ = tan( θ / 2 ).
P3d OnL1( Real tau ) { return P3d( 4, 4 * tau, -4 * tau ); }
P3d OnL2( Real tau ) { return P3d( -4, 4 / tau, 4 / tau ); }
Real U( Real tau ) { return 4 * sqrt( 2.0 ) * ( tau - tan( Arc( 30 ) ) ); }  // Row1's parameter

class Hyperboloid: public ParamSurface
{
public:
  P3d SurfacePoint( Real u, Real v )
  {
    const Real r = 4 * sqrt( 1 + v * v / 16 );
    return P3d( r * cos( u ), r * sin( u ), v );
  }
};
Hyperboloid H;

void Scene::Init( )
{
  const Real t1 = tan( Arc( 30 ) ), t2 = tan( Arc( 45 ) ), t3 = tan( Arc( 60 ) );
  Row1.Def( OnL1( t1 ), OnL1( t2 ), OnL1( t3 ) );
  Row2.Def( OnL2( t1 ), OnL2( t2 ), OnL2( t3 ) );
  Proj.Def( Row1, Row2 );
  Strip.Def( Color( 1, 0.7f, 0.35f ), Proj, 40, 6, U( 0.6 ), U( 1.7 ), 0, 1 );
  Q.DefCentral( Origin, 4, 4, 4, 1, 1, -1 );
  H.Def( Color( 0.85f, 0.9f, 1, 0.45f ), 72, 24, 0, 2 * PI, -7, 7 );
  Phi = 0;
  AllowRestart( );
}

// The generator X X' of the projectivity, between the planes z = −7 and z = 7.
void DrawGenerator( Real theta )
{
  const Real tau = tan( theta / 2 );
  if ( fabs( tau ) < 0.05 || fabs( tau ) > 20 ) return;  // its partner is (nearly) at infinity
  const StrL3d g = Proj.JoiningLine( OnL1( tau ) );
  if ( fabs( g.GetDir( ).z ) < 1e-9 ) return;
  const Real a = ( -7 - g.GetPoint( ).z ) / g.GetDir( ).z, b = ( 7 - g.GetPoint( ).z ) / g.GetDir( ).z;
  g.Draw( DarkGray, a, b, THIN, 0.02 );
}

void Scene::Draw( )
{
  Strip.Shade( SMOOTH, REFLECTING );
  H.Shade( SMOOTH );
  for ( int i = 0; i < 72; i++ ) DrawGenerator( 2 * PI * ( i + 0.5 ) / 72 );
  Row1.GetLine( ).Draw( Blue, -14, 8, THICK );
  Row2.GetLine( ).Draw( Blue, -8, 14, THICK );
  const Color pair[3] = { Red, Orange, Magenta };
  for ( int i = 1; i <= 3; i++ )
  {
    P3d X = Row1.GetPoint( i ), Y = Proj.MapPoint( X );
    StraightLine3d( pair[ i - 1 ], X, Y, THICK, 0.05 );
    X.Mark( pair[ i - 1 ], 0.3, 0.15 );
    Y.Mark( pair[ i - 1 ], 0.3, 0.15 );
  }
  // polarity: the point P, and where the generators meet its polar plane (the contact conic)
  P3d P( 11 * cos( Arc( Phi ) ), 11 * sin( Arc( Phi ) ), 3 * sin( Arc( 2 * Phi ) ) );
  Plane polar = Q.PolarPlane( P );
  for ( int i = 0; i < 72; i++ )
  {
    const Real tau = tan( PI * ( i + 0.5 ) / 72 );
    if ( fabs( tau ) < 0.05 || fabs( tau ) > 20 ) continue;
    std::optional<P3d> T = polar.Intersection( Proj.JoiningLine( OnL1( tau ) ) );
    if ( T && fabs( T->z ) < 7 )
    {
      StraightLine3d( Green, P, *T, THIN, 0.05 );
      T->Mark( DarkGreen, 0.1 );
    }
  }
  P.Mark( DarkGreen, 0.35, 0.18 );
  PrintString( Blue, -13, 9, "l1, l2: the carriers of the point rows" );
  PrintString( DarkGreen, -13, 8, "P, its polar plane and the tangents along it" );
}

void Scene::Animate( )
{
  Phi += 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 44, 25, 16 );
    ParallelLight( 1, 2, 3 );
  }
}
