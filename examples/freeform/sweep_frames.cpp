// sweep_frames: an ellipse swept along a helix twice — carried by the Frenet frame (left) and by
// the rotation-minimizing frame of the double reflection method (right). The Frenet frame turns
// about the tangent with the helix's torsion, the rotation-minimizing one does not: the lines
// through the ends of the ellipses' short axes (black and dark red) keep to the top and the
// bottom of the coil on the left, and wind round the tube on the right. The arrows show e1 (red, the ellipse's long axis) and e2 (green) of both frames
// at a point running along the paths (sweeps, chapter 3).
#include "opengeom.h"

class Helix: public ParamCurve3d
{
public:
  void Def( Real x )
  {
    X = x;
    ParamCurve3d::Def( Black, 200, 0, 4 * PI );
  }
  virtual P3d CurvePoint( Real t ) { return P3d( X + A * cos( t ), A * sin( t ), B * t - 2 * PI * B ); }
  virtual V3d FirstDerivative( Real t ) { return V3d( -A * sin( t ), A * cos( t ), B ); }
  virtual V3d SecondDerivative( Real t ) { return V3d( -A * cos( t ), -A * sin( t ), 0 ); }
  virtual V3d ThirdDerivative( Real t ) { return V3d( A * sin( t ), -A * cos( t ), 0 ); }
private:
  Real X;
  static constexpr Real A = 3, B = 0.75;
};

class Ellipse: public ParamCurve3d
{
public:
  void Def( Real a, Real b )
  {
    A = a;
    B = b;
    ParamCurve3d::Def( Black, 100, 0, 2 * PI );
  }
  // Clockwise about the tangent, so that the sweep's normals S_u × S_v point outward.
  virtual P3d CurvePoint( Real v ) { return P3d( A * cos( v ), -B * sin( v ), 0 ); }
  virtual V3d FirstDerivative( Real v ) { return V3d( -A * sin( v ), -B * cos( v ), 0 ); }
  virtual V3d SecondDerivative( Real v ) { return V3d( -A * cos( v ), B * sin( v ), 0 ); }
private:
  Real A, B;
};

Helix LeftPath, RightPath;
Ellipse Profile;
PathSurface Frenet, Rmf;
Real U;

void DrawFrame( PathSurface &s, Real u )
{
  MovingFrame f = s.FrameAt( u );
  StraightLine3d( Red, f.origin, f.origin + 2.6 * f.e1, THICK, 0.05 );
  StraightLine3d( DarkGreen, f.origin, f.origin + 1.6 * f.e2, THICK, 0.05 );
  f.origin.Mark( Black, 0.12 );
  s.ULine( Black, u, MEDIUM );
}

void Scene::Init( )
{
  LeftPath.Def( -5.5 );
  RightPath.Def( 5.5 );
  Profile.Def( 1.2, 0.45 );
  Frenet.Def( Yellow, 161, 49, LeftPath, Profile, FRENET_FRAME );
  Rmf.Def( LightBlue, 161, 49, RightPath, Profile, ROTATION_MINIMIZING_FRAME );
  U = 0.3;
  AllowRestart( );
}

void Scene::Draw( )
{
  Frenet.Shade( SMOOTH, REFLECTING );
  Rmf.Shade( SMOOTH, REFLECTING );
  // The ends of the ellipse's short axis (v = π/2 and 3π/2), carried along.
  Frenet.VLine( Black, PI / 2, THICK );
  Rmf.VLine( Black, PI / 2, THICK );
  Frenet.VLine( DarkRed, 1.5 * PI, THICK );
  Rmf.VLine( DarkRed, 1.5 * PI, THICK );
  DrawFrame( Frenet, U );
  DrawFrame( Rmf, U );
  StraightLine3d( Gray, P3d( -5.5, 0, -6 ), P3d( -5.5, 0, 6 ), THIN );
  StraightLine3d( Gray, P3d( 5.5, 0, -6 ), P3d( 5.5, 0, 6 ), THIN );
  PrintString( Black, -13, 9, "Frenet frame" );
  PrintString( Black, 4, 9, "rotation-minimizing frame" );
}

void Scene::Animate( )
{
  U += 0.05;
  if ( U > 4 * PI - 0.3 )
    U = 0.3;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 6, -30, 11 );
    ParallelLight( 0.4, -1, 1.2 );
  }
}
