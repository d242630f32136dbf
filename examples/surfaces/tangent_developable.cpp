// tangent_developable: the surface of the tangents of a helix, a developable surface whose
// striction curve is the helix itself (its edge of regression, black): the two sheets v > 0 and
// v < 0 meet there in a sharp edge. A tangent runs along; the Gaussian curvature is zero
// everywhere.
#include "opengeom.h"
#include "ruled_surface.h"

class Helix: public ParamCurve3d
{
public:
  virtual P3d CurvePoint( Real u )
  {
    return P3d( 5 * cos( u ), 5 * sin( u ), 0.9 * u - 5.5 );
  }
};

Helix Curve;
TangentDevelopable Surf;
Real U;

void Scene::Init( )
{
  Curve.Def( Black, 300, 0, 4 * PI );
  Surf.Def( Yellow, Curve, -5, 5, 160, 24 );
  U = 1;
  AllowRestart( );
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.Contour( DarkGray, THIN );
  for ( int i = 0; i <= 32; i++ )
    Surf.DrawGenerator( Gray, 4 * PI * i / 32, THIN );
  Curve.Draw( VERY_THICK );
  Surf.DrawGenerator( Red, U, VERY_THICK );
  Curve.CurvePoint( U ).Mark( Red, 0.25, 0.12 );
}

void Scene::Animate( )
{
  U += 4 * PI / 300;
  if ( U > 4 * PI )
    U -= 4 * PI;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 30, 20, 14 );
    ParallelLight( 1, 2, 3 );
  }
}
