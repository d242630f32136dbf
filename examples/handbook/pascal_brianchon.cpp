// pascal_brianchon: Pascal's line of a hexagon inscribed in a conic and Brianchon's point of the
// hexagon of its tangents (handbook 2.5, Example 2.31, Figure 2.44). The six points wander on a
// breathing ellipse within ranges chosen so that both figures stay on the screen: the three
// Pascal points far apart, each on the two hexagon sides drawn through it, and the three
// diagonals of the tangent hexagon drawn through Brianchon's point.
#include "opengeom.h"

Conic C;
P2d A[3], B[3]; // six points on conic
StrL2d a[3], b[3]; // six tangents of conic

// pulsing reals for animation: the ellipse's semi-axis and the parameters of five points on it
PulsingReal Semi, Phi[5];
const P2d Mid( 3.9, 2.0 );
const Real SemiB = 4.58;

// The segment of the line through P and Q that reaches over P, Q and R (R on that line).
void DrawOver( Color col, const P2d &P, const P2d &Q, const P2d &R, ThinOrThick thickness )
{
  StrL2d s( P, Q );
  Real t[3] = { 0, s.GetParameter( Q ), s.GetParameter( R ) };
  Real t0 = fmin( t[0], fmin( t[1], t[2] ) ), t1 = fmax( t[0], fmax( t[1], t[2] ) );
  s.Draw( col, t0 - 0.8, t1 + 0.8, thickness );
}

void Scene::Init( )
{
  // initialize pulsing reals
  Semi.Def( 7.17, 0.004, 6.9, 7.45, HARMONIC );
  const Real phi0[5] = { 4.98, 1.07, 3.64, 5.78, 4.35 };
  const Real speed[5] = { 0.0021, -0.0017, 0.0013, -0.0024, 0.0019 };
  for ( int i = 0; i < 5; i++ )
    Phi[i].Def( phi0[i], speed[i], phi0[i] - 0.08, phi0[i] + 0.08, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  // define conic
  P2d P[5];
  int i;
  for ( i = 0; i < 5; i++ )
    P[i].Def( Mid.x + Semi( ) * cos( Phi[i]( ) ), Mid.y + SemiB * sin( Phi[i]( ) ) );
  C.Def( Black, 100, P );

  // initialize points on conic
  A[0] = P[0], A[1] = P[1], A[2] = P[2];
  B[0] = P[3], B[1] = P[4];
  B[2] = A[2];
  B[2].Reflect( C.MajorAxis( ) );

  // initialize tangents of conic
  for ( i = 0; i < 3; i++ )
  {
    a[i] = C.GetPolar( A[i] );
    b[i] = C.GetPolar( B[i] );
  }

  // three points on PASCAL axis
  P2d S[3];
  S[0] = StrL2d( A[1], B[2] ) * StrL2d( A[2], B[1] );
  S[1] = StrL2d( A[0], B[2] ) * StrL2d( A[2], B[0] );
  S[2] = StrL2d( A[1], B[0] ) * StrL2d( A[0], B[1] );

  // point of BRIANCHON
  P2d T[3], U[3];
  T[0] = a[1] * b[2], U[0] = a[2] * b[1];
  T[1] = a[0] * b[2], U[1] = a[2] * b[0];
  T[2] = a[1] * b[0], U[2] = a[0] * b[1];
  P2d Q = StrL2d( T[0], U[0] ) * StrL2d( T[1], U[1] );

  C.Draw( THICK );
  // the tangents, each over its point of contact and the two vertices of the tangent hexagon on it
  DrawOver( LightBlue, A[0], T[1], U[2], THIN );
  DrawOver( LightBlue, A[1], T[0], T[2], THIN );
  DrawOver( LightBlue, A[2], U[0], U[1], THIN );
  DrawOver( LightBlue, B[0], U[1], T[2], THIN );
  DrawOver( LightBlue, B[1], U[0], U[2], THIN );
  DrawOver( LightBlue, B[2], T[0], T[1], THIN );
  // the hexagon's sides [A_i, B_j], each over the Pascal point S_k on it
  DrawOver( Green, A[1], B[2], S[0], THIN );
  DrawOver( Green, A[2], B[1], S[0], THIN );
  DrawOver( Green, A[0], B[2], S[1], THIN );
  DrawOver( Green, A[2], B[0], S[1], THIN );
  DrawOver( Green, A[1], B[0], S[2], THIN );
  DrawOver( Green, A[0], B[1], S[2], THIN );
  // the tangent hexagon's diagonals, each over Brianchon's point
  for ( i = 0; i < 3; i++ )
    DrawOver( Blue, T[i], U[i], Q, MEDIUM );
  StraightLine2d( Red, S[0], S[1], THICK );
  StraightLine2d( Red, S[1], S[2], THICK );
  for ( i = 0; i < 3; i++ )
  {
    T[i].Mark( Blue, 0.15 );
    U[i].Mark( Blue, 0.15 );
    A[i].Mark( Black, 0.18 );
    B[i].Mark( Black, 0.18 );
    S[i].Mark( Red, 0.25, 0.12 );
  }
  Q.Mark( Blue, 0.3, 0.15 );
  Q.AttachString( Blue, 0.4, -0.6, "Brianchon's point" );
  S[0].AttachString( Red, 0.3, 0.3, "Pascal's line" );
}

void Scene::Animate( )
{
  Semi.Next( );
  for ( int i = 0; i < 5; i++ )
    Phi[i].Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -15.0, 15.0, -10.0, 10.0 );
  }
}
