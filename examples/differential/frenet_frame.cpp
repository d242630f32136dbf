// frenet_frame: the moving frame of a space curve — tangent t (red), principal normal n (green)
// and binormal b (blue) run along a torus knot; with them the osculating circle in the
// osculating plane (t, n) and the values of curvature and torsion, and the moving point's trace
// of Frenet's formulas t' = κ n, n' = −κ t + τ b, b' = −τ n (handbook 5.3, differential geometry).
#include "opengeom.h"

// A (2, 3) torus knot: three times around the axis while twice through the hole.
class TorusKnot: public ParamCurve3d
{
public:
  P3d CurvePoint( Real u )
  {
    const Real r = 5 + 1.8 * cos( 3 * u );
    return P3d( r * cos( 2 * u ), r * sin( 2 * u ), 1.8 * sin( 3 * u ) );
  }
};

TorusKnot Knot;
Real U;

void Scene::Init( )
{
  Knot.Def( Black, 400, 0, 2 * PI );
  U = 0.3;
  AllowRestart( );
}

void Scene::Draw( )
{
  Knot.Draw( THICK );
  Knot.DrawFrenetFrame( U, 2.5, THICK );
  Circ3d osc = Knot.OsculatingCircle( Orange, U, 120 );
  osc.Draw( MEDIUM );
  Knot.CurvatureCenter( U ).Mark( Orange, 0.15 );
  // the osculating plane as a translucent square about the osculating circle
  V3d t, n, b;
  Knot.FrenetFrame( U, t, n, b );
  const P3d P = Knot.CurvePoint( U );
  const Real rho = Knot.RadiusOfCurvature( U );
  const P3d M = P + rho * n;
  const Real h = rho + 0.8;
  Poly3d plane;
  plane.Def( Color( 1, 0.8f, 0.3f, 0.25f ), { M + h * t + h * n, M - h * t + h * n, M - h * t - h * n, M + h * t - h * n } );
  plane.Shade( );
  P.Mark( Black, 0.2, 0.1 );
  PrintString( Black, -13, 9.0, "u = %.3f:  curvature %.4f,  torsion %.4f,  radius of curvature %.3f", U,
               Knot.Curvature( U ), Knot.Torsion( U ), Knot.RadiusOfCurvature( U ) );
  PrintString( Red, -13, 8.0, "tangent t" );
  PrintString( Green, -9.8, 8.0, "principal normal n" );
  PrintString( Blue, -3.3, 8.0, "binormal b" );
}

void Scene::Animate( )
{
  U += 2 * PI / 360;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 14, 18, 32 );
  }
}
