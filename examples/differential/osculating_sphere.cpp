// osculating_sphere: the sphere through four neighbouring points of a space curve — its centre
// lies on the polar axis (through the centre of curvature along the binormal) at the distance
// ρ' / τ from the osculating circle's centre, so its radius is sqrt( ρ² + (ρ' / τ)² ). The
// centres trace the edge of regression of the polar developable (drawn, ruled by the polar
// axes), the envelope of the curve's normal planes. Curve: a conical helix (handbook 5.3).
#include "opengeom.h"

class ConicalHelix: public ParamCurve3d
{
public:
  P3d CurvePoint( Real u )
  {
    const Real r = 1.2 + 0.35 * u;
    return P3d( r * cos( 2 * u ), r * sin( 2 * u ), 1.2 * u - 4 );
  }
};

ConicalHelix Curve;
AssociatedCurve3d Centers;
PolarDevelopable Polar;
Real U;

void Scene::Init( )
{
  Curve.Def( Black, 300, 0, 7 );
  Centers.DefOsculatingSphereCenters( Magenta, Curve, 300 );
  Polar.Def( Color( 0.6f, 0.8f, 1.0f, 0.45f ), Curve, 120, 12, -3, 3 );
  U = 0.5;
  AllowRestart( );
}

void Scene::Draw( )
{
  // The curve, its osculating circle and sphere and the centres of the spheres are what the
  // picture is about; the strip is a piece of the polar developable, which runs on without
  // bound, and the polar axis a line.
  Essential( true );
  Curve.Draw( VERY_THICK );
  Centers.Draw( THICK );
  Essential( false );
  Polar.Shade( SMOOTH );
  const P3d P = Curve.CurvePoint( U );
  const P3d M = Curve.OsculatingSphereCenter( U );
  const Real R = Curve.OsculatingSphereRadius( U );
  Sphere S;
  S.Def( Color( 1, 0.65f, 0.3f, 0.4f ), M, R, 40 );
  Essential( true );
  S.Shade( SMOOTH, REFLECTING );
  Circ3d osc = Curve.OsculatingCircle( Red, U, 120 );
  osc.Draw( THICK );
  Essential( false );
  Curve.PolarAxis( U ).Draw( Blue, -4, 4, MEDIUM );
  Essential( true );
  StraightLine3d( Gray, P, M, MEDIUM );
  P.Mark( Black, 0.18, 0.09 );
  M.Mark( Magenta, 0.18, 0.09 );
  Curve.CurvatureCenter( U ).Mark( Red, 0.15 );
  Essential( false );
  const Real rho = Curve.RadiusOfCurvature( U ), q = Curve.RadiusOfCurvatureChange( U ) / Curve.Torsion( U );
  PrintString( Black, -13, 9.0, "osculating sphere: R = %.4f,  sqrt( $rho$² + ($rho$' / $tau$)² ) = %.4f", R, sqrt( rho * rho + q * q ) );
  PrintString( Red, -13, 8.0, "osculating circle, $rho$ = %.4f", rho );
  PrintString( Magenta, -13, 7.0, "centres of the osculating spheres" );
  // four-point contact: neighbouring points leave the sphere only to the fourth order
  const Real d1 = fabs( Curve.CurvePoint( U + 0.1 ).Distance( M ) - R ), d2 = fabs( Curve.CurvePoint( U + 0.2 ).Distance( M ) - R );
  PrintString( Gray, -13, 6.0, "distance from the sphere at u + 0.1: %.1e, at u + 0.2: %.1e", d1, d2 );
}

void Scene::Animate( )
{
  U += 0.02;
  if ( U > 6.5 ) U = 0.5;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // far enough for the sphere of the curve's upper end (radius 3.7 about z = 4.75), looking
    // above the middle, so that the figure stays below the four lines of text
    DefaultCamera( 24.7, 18.2, 14.7 );
    ChangeTarget( 0, 0, 3 );
  }
}
