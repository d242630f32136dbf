// spherical_indicatrix: the spherical images of a space curve's moving frame — the tangent
// (red), principal normal (green) and binormal (blue) indicatrix, the unit vectors laid off from
// the centre of the unit sphere. The tangent image runs at the speed κ, the binormal image at
// the speed |τ| (per arc length of the curve); a cusp of the binormal image marks a zero of the
// torsion. Curve: a circle bent up and down twice, like the seam of a tennis ball (handbook 5.3,
// differential geometry).
#include "opengeom.h"

class Wave: public ParamCurve3d
{
public:
  P3d CurvePoint( Real u )
  {
    return P3d( 5 * cos( u ) - 9, 5 * sin( u ), 2 * sin( 2 * u ) );
  }
};

Wave Curve;
AssociatedCurve3d Tangents, Normals, Binormals;
Sphere Unit;
Real U;
const P3d Center( 5, 0, 0 );
const Real R = 4;

void Scene::Init( )
{
  Curve.Def( Black, 300, 0, 2 * PI );
  Tangents.DefSphericalIndicatrix( Red, Curve, TANGENT_VECTOR, Center, R, 300 );
  Normals.DefSphericalIndicatrix( Green, Curve, PRINCIPAL_NORMAL, Center, R, 300 );
  Binormals.DefSphericalIndicatrix( Blue, Curve, BINORMAL_VECTOR, Center, R, 300 );
  Unit.Def( Color( 0.97f, 0.95f, 0.88f ), Center, R, 60 );
  U = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Curve.Draw( VERY_THICK );
  Unit.Shade( SMOOTH, REFLECTING );
  Tangents.Draw( THICK );
  Normals.Draw( THICK );
  Binormals.Draw( THICK );
  // the frame at the moving point, and the same vectors from the centre of the sphere
  Curve.DrawFrenetFrame( U, 2.5, THICK );
  V3d t, n, b;
  Curve.FrenetFrame( U, t, n, b );
  StraightLine3d( Red, Center, Center + R * t, MEDIUM );
  StraightLine3d( Green, Center, Center + R * n, MEDIUM );
  StraightLine3d( Blue, Center, Center + R * b, MEDIUM );
  ( Center + R * t ).Mark( Red, 0.15 );
  ( Center + R * n ).Mark( Green, 0.15 );
  ( Center + R * b ).Mark( Blue, 0.15 );
  Curve.CurvePoint( U ).Mark( Black, 0.18, 0.09 );
  PrintString( Black, -13, 9.0, "spherical images of the moving frame: curvature %.3f, torsion %.3f", Curve.Curvature( U ),
               Curve.Torsion( U ) );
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
    DefaultCamera( 8, -36, 24 );
    ChangeTarget( -2, 0, 0 );
    ParallelLight( 1, -2, 3 );
  }
}
