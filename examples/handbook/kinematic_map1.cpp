// kinematic_map1: the kinematic counter image of the coupler motion of a four-bar linkage. Each
// position A, B of the moving rod defines the motion A0 ↦ A, B0 ↦ B; the lines with image pairs
// {A0, A} and {B0, B} meet in the point K of space that the kinematic map assigns to it. K runs on
// the intersection of two quadrics, a space curve of order four (handbook 2.3, Example 2.24,
// Figures 2.31 and 2.32). The reference position (Al, Bl) is the initial one turned about its
// midpoint against every position of the coupler: with the initial position itself the motion
// passes through the identity, whose image lies at infinity, and k would leave the picture. So k
// is a closed curve, drawn whole from the first frame; the point K runs on it.
#include "opengeom.h"

const Real D = 2;              // the planes π± : z = ±D
KinematicMap Kappa( D );
FourBarLinkage Mechanism;
P3d Al, Bl;                    // the reference positions of A and B (left image points)
PathCurve3d KinPath;           // k so far
PathCurve3d KinCurve;          // k whole: one turn of the crank
Poly3d Frame[3];               // [x, y] and the planes π+, π−

void Scene::Init( )
{
  // LA = 2.5, LM = 5, AB = 3, MB = 4.6: a crank-rocker whose coupler turns through more than 110°
  P2d L( -2.5, -1 ), M( 2.5, -1 ), A( -2.5, 1.5 );
  Circ2d a, m;
  a.Def( NoColor, A, 3 );
  m.Def( NoColor, M, 4.6 );
  P2d B1, B2;
  a.SectionWithCircle( m, B1, B2 );
  Mechanism.Def( L, M, A, B1.y > B2.y ? B1 : B2 );
  // the coupler's angles against its initial direction over one turn of the crank
  const P2d A0 = Mechanism.GetA( ), B0 = Mechanism.GetB( );
  const V2d d0 = B0 - A0;
  FourBarLinkage linkage = Mechanism;
  Real lo = 0, hi = 0;
  for ( int i = 0; i < 360; i++ )
  {
    linkage.Rotate( 1 );
    const V2d d = linkage.GetB( ) - linkage.GetA( );
    const Real psi = Deg( atan2( d0.x * d.y - d0.y * d.x, d0 * d ) );
    lo = fmin( lo, psi );
    hi = fmax( hi, psi );
  }
  // the reference: turned so that every motion of the coupler is a rotation through −90° ± (hi − lo)/2
  P2d al = A0, bl = B0;
  const P2d mid = 0.5 * ( A0 + B0 );
  al.Rotate( mid, 0.5 * ( lo + hi ) + 90 );
  bl.Rotate( mid, 0.5 * ( lo + hi ) + 90 );
  Al = P3d( al.x, al.y, 0 );
  Bl = P3d( bl.x, bl.y, 0 );
  KinPath.Def( Red, 2000 );
  KinCurve.Def( DarkRed, 400 );
  for ( int i = 0; i <= 360; i++, linkage.Rotate( 1 ) )
    KinCurve.AddPoint( *Kappa.CounterImage( al, linkage.GetA( ), bl, linkage.GetB( ) ) );
  const Real z[3] = { 0, D, -D };
  const Color col[3] = { Color( 0.6f, 0.6f, 0.6f, 0.35f ), Color( 0.4f, 0.6f, 1.0f, 0.25f ), Color( 0.4f, 1.0f, 0.6f, 0.25f ) };
  for ( int i = 0; i < 3; i++ )
  {
    Frame[i].Def( col[i], 4, FILLED );
    Frame[i][1]( -7.5, -3.5, z[i] );
    Frame[i][2]( 4.5, -3.5, z[i] );
    Frame[i][3]( 4.5, 4.5, z[i] );
    Frame[i][4]( -7.5, 4.5, z[i] );
  }
  AllowRestart( );
}

// The segment of the line PQ that reaches over P, Q and R (R on that line).
void DrawOver( Color col, const P3d &P, const P3d &Q, const P3d &R, ThinOrThick thickness )
{
  const V3d d = Q - P;
  const Real t = ( R - P ) * d / ( d * d );
  StraightLine3d( col, P + fmin( 0.0, t ) * d, P + fmax( 1.0, t ) * d, thickness );
}

void Scene::Draw( )
{
  P3d Ar( Mechanism.GetA( ).x, Mechanism.GetA( ).y, 0 ), Br( Mechanism.GetB( ).x, Mechanism.GetB( ).y, 0 );
  P3d A_plus, A_minus, B_plus, B_minus;
  Kappa.SetPoints( P2d( Al.x, Al.y ), P2d( Ar.x, Ar.y ), A_plus, A_minus );
  Kappa.SetPoints( P2d( Bl.x, Bl.y ), P2d( Br.x, Br.y ), B_plus, B_minus );
  const P3d K = *Kappa.CounterImage( P2d( Al.x, Al.y ), P2d( Ar.x, Ar.y ), P2d( Bl.x, Bl.y ), P2d( Br.x, Br.y ) );
  // the lines of the image pairs {Al, A} and {Bl, B}: they meet in K
  DrawOver( Blue, A_plus, A_minus, K, THIN );
  DrawOver( Green, B_plus, B_minus, K, THIN );
  StraightLine3d( LightBlue, A_plus, P3d( A_plus.x, A_plus.y, 0 ), THIN );
  StraightLine3d( LightBlue, A_minus, P3d( A_minus.x, A_minus.y, 0 ), THIN );
  StraightLine3d( LightGreen, B_plus, P3d( B_plus.x, B_plus.y, 0 ), THIN );
  StraightLine3d( LightGreen, B_minus, P3d( B_minus.x, B_minus.y, 0 ), THIN );
  KinCurve.Draw( MEDIUM );
  KinPath.Draw( THICK, 0, 10 );
  // the mechanism in [x, y]
  P3d L3( Mechanism.GetL( ).x, Mechanism.GetL( ).y, 0 ), M3( Mechanism.GetM( ).x, Mechanism.GetM( ).y, 0 );
  StraightLine3d( Black, L3, Ar, THICK );
  StraightLine3d( Black, Ar, Br, THICK );
  StraightLine3d( Black, M3, Br, THICK );
  StraightLine3d( Gray, Al, Bl, THIN );
  L3.Mark( Black, 0.2, 0.1 );
  M3.Mark( Black, 0.2, 0.1 );
  Ar.Mark( Blue, 0.18 );
  Br.Mark( Green, 0.18 );
  Al.Mark( Blue, 0.15, 0.08 );
  Bl.Mark( Green, 0.15, 0.08 );
  A_plus.Mark( Blue, 0.12 );
  A_minus.Mark( Blue, 0.12 );
  B_plus.Mark( Green, 0.12 );
  B_minus.Mark( Green, 0.12 );
  K.Mark( Red, 0.25 );
  // the translucent frames last, so that everything shows through them
  for ( int i = 0; i < 3; i++ )
    Frame[i].Shade( );
}

void Scene::Animate( )
{
  KinPath.AddPoint( *Kappa.CounterImage( P2d( Al.x, Al.y ), Mechanism.GetA( ), P2d( Bl.x, Bl.y ), Mechanism.GetB( ) ) );
  Mechanism.Rotate( 1 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 30, -34, 14 );
    ChangeTarget( -1.5, 0.5, 1.8 );
    ZoomIn( 1.6 );
  }
}
