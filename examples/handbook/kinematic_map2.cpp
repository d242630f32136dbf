// kinematic_map2: the kinematic map the other way round — a space curve k (here a helix; the
// handbook's figure uses a cubic circle) defines a one-parameter motion of [x, y]. Each point K of k gives the
// rotation about (K.x, K.y) through 2·atan(−D / K.z); the trajectory of a point P0 is drawn, and
// the polodes: the image points of the tangents of k (handbook 2.3, Example 2.24, Figure 2.33).
// With the motion taking left image points to right ones (the handbook's TransformPoint), the
// right images lie on the fixed polode and the left ones on the moving polode; the handbook's text
// names them the other way round (tests/kinematics/kinematic_map_test.cpp checks which is which).
// The curves are drawn whole from the first frame; K, its motion and the poles run along them.
#include "opengeom.h"

const Real D = 2;
KinematicMap Kappa( D );
const P2d P0( 3, 0 );
PathCurve3d Trajectory, FixedPolode, MovingPolode, KinPath;
Real U, DeltaU;

// the kinematic counter image k of the motion: a helix, whose tangents are never horizontal (a
// horizontal tangent would put the poles at infinity)
P3d KinClm( Real u )
{
  return P3d( 2 * cos( u ), 2 * sin( u ), 2 + u );
}

// its tangent (a central difference: k is smooth)
StrL3d KinTangent( Real u )
{
  const Real h = 1e-5;
  return StrL3d( KinClm( u ), KinClm( u + h ) - KinClm( u - h ) );
}

void Scene::Init( )
{
  U = -2;
  DeltaU = 0.02;
  Trajectory.Def( Blue, 2000 );
  FixedPolode.Def( PureRed, 2000 );
  MovingPolode.Def( PureGreen, 2000 );
  KinPath.Def( Black, 2000 );
  // the whole curves: k for u in [−2, 2], the trajectory of P0 and the two polodes
  for ( int i = 0; i <= 200; i++ )
  {
    const Real u = -2 + 4.0 * i / 200;
    const P3d K = KinClm( u );
    P2d F, M;
    Kappa.InvSetPoints( KinTangent( u ), M, F );
    const P2d P = Kappa.TransformPoint( K, P0 );
    KinPath.AddPoint( K );
    Trajectory.AddPoint( P3d( P.x, P.y, 0 ) );
    FixedPolode.AddPoint( P3d( F.x, F.y, 0 ) );
    MovingPolode.AddPoint( P3d( M.x, M.y, 0 ) );
  }
  AllowRestart( );
}

void Scene::Draw( )
{
  const P3d K = KinClm( U );
  P2d F, M;
  Kappa.InvSetPoints( KinTangent( U ), M, F );
  const P2d P = Kappa.TransformPoint( K, P0 );
  KinPath.Draw( THICK );
  Trajectory.Draw( MEDIUM );
  FixedPolode.Draw( MEDIUM );
  MovingPolode.Draw( MEDIUM );
  // K, its normal projection (the centre of the rotation), the tangent of k
  const P3d Kp( K.x, K.y, 0 );
  StraightLine3d( Gray, K, Kp, THIN );
  StrL3d t = KinTangent( U );
  t.Draw( Orange, -2, 2, MEDIUM );
  K.Mark( Black, 0.15 );
  Kp.Mark( Gray, 0.1 );
  P3d( F.x, F.y, 0 ).Mark( PureRed, 0.2, 0.1 );
  P3d( M.x, M.y, 0 ).Mark( PureGreen, 0.2, 0.1 );
  P3d( P.x, P.y, 0 ).Mark( Blue, 0.15 );
  P3d( P0.x, P0.y, 0 ).Mark( Blue, 0.12, 0.06 );
  ShowAxes3d( DarkGray, 5, 5, 6 );
}

void Scene::Animate( )
{
  U += DeltaU;
  if ( fabs( U ) > 2 )  // back along k: the motion runs backwards over the same paths
    DeltaU = -DeltaU;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // from higher up than the handbook's view, so that the curves in [x, y] open up, aimed at
    // their middle
    DefaultCamera( 24, -28, 26 );
    ChangeTarget( 1.8, 1.3, 1.5 );
    ZoomIn( 1.35 );
  }
}
