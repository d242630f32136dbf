// kinematic_map1: the kinematic counter image of the coupler motion of a four-bar linkage. Each
// position A, B of the moving rod defines the motion A0 ↦ A, B0 ↦ B; the lines with image pairs
// {A0, A} and {B0, B} meet in the point K of space that the kinematic map assigns to it. K runs on
// the intersection of two quadrics, a space curve of order four (handbook 2.3, Example 2.24,
// Figures 2.31 and 2.32).
#include "opengeom.h"

const Real D = 2;              // the planes π± : z = ±D
KinematicMap Kappa( D );
FourBarLinkage Mechanism;
P3d Al, Bl;                    // the initial positions of A and B (left image points)
PathCurve3d KinPath;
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
  Al = P3d( Mechanism.GetA( ).x, Mechanism.GetA( ).y, 0 );
  Bl = P3d( Mechanism.GetB( ).x, Mechanism.GetB( ).y, 0 );
  KinPath.Def( Red, 2000 );
  const Real z[3] = { 0, D, -D };
  const Color col[3] = { Color( 0.6f, 0.6f, 0.6f, 0.35f ), Color( 0.4f, 0.6f, 1.0f, 0.25f ), Color( 0.4f, 1.0f, 0.6f, 0.25f ) };
  for ( int i = 0; i < 3; i++ )
  {
    Frame[i].Def( col[i], 4, FILLED );
    Frame[i][1]( -7, -6, z[i] );
    Frame[i][2]( 7, -6, z[i] );
    Frame[i][3]( 7, 6, z[i] );
    Frame[i][4]( -7, 6, z[i] );
  }
  AllowRestart( );
}

void Scene::Draw( )
{
  P3d Ar( Mechanism.GetA( ).x, Mechanism.GetA( ).y, 0 ), Br( Mechanism.GetB( ).x, Mechanism.GetB( ).y, 0 );
  P3d A_plus, A_minus, B_plus, B_minus;
  Kappa.SetPoints( P2d( Al.x, Al.y ), P2d( Ar.x, Ar.y ), A_plus, A_minus );
  Kappa.SetPoints( P2d( Bl.x, Bl.y ), P2d( Br.x, Br.y ), B_plus, B_minus );
  StraightLine3d( Blue, A_plus, A_minus, THIN );
  StraightLine3d( Green, B_plus, B_minus, THIN );
  StraightLine3d( LightBlue, A_plus, P3d( A_plus.x, A_plus.y, 0 ), THIN );
  StraightLine3d( LightBlue, A_minus, P3d( A_minus.x, A_minus.y, 0 ), THIN );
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
  if ( KinPath.Size( ) > 0 )
    KinPath.Points( ).back( ).Mark( Red, 0.2 );
  // the translucent frames last, so that everything shows through them
  for ( int i = 0; i < 3; i++ )
    Frame[i].Shade( );
}

void Scene::Animate( )
{
  Mechanism.Rotate( 1 );
  auto K = Kappa.CounterImage( P2d( Al.x, Al.y ), Mechanism.GetA( ), P2d( Bl.x, Bl.y ), Mechanism.GetB( ) );
  // near the start position the motion is almost the identity and K far away: not drawn
  if ( K && fabs( K->z ) < 5 * D )
    KinPath.AddPoint( *K );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 30, -34, 10 );
    ChangeTarget( 0, 0, -3 );
  }
}
