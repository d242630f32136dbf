// normal_surfaces: a ruled surface as the path surface of a moving straight line, its central
// line (the striction curve, where neighbouring generators come closest) and the normal surface
// along it: the ruled surface of the surface normals along the central line (handbook preface,
// Figure 1.4 left).
#include "opengeom.h"
#include "ruled_surface.h"

// The line runs along a wavy ellipse and turns about it while it goes round.
class MyRuledSurface: public RuledSurface
{
public:
  virtual P3d DirectrixPoint( Real u )
  {
    return P3d( 7 * cos( u ), 5 * sin( u ), 1.2 * sin( 3 * u ) );
  }
  virtual V3d DirectionVector( Real u )
  {
    return V3d( -sin( u ) + 0.4 * cos( 2 * u ), cos( u ), 1.1 + 0.5 * sin( u ) );
  }
};

MyRuledSurface Surf;
NormalSurface Normals;
Real U;

P2d CentralLine( Real t )
{
  return P2d( t, Surf.CentralParameter( t ) );
}

void Scene::Init( )
{
  Surf.Def( Yellow, 120, 12, 0, 2 * PI, -3.5, 3.5 );
  Normals.Def( Green, Surf, CentralLine, 120, 4, 0, 2 * PI, -2.5, 2.5 );
  U = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.Contour( Black, MEDIUM );
  Normals.Shade( SMOOTH, NOT_REFLECTING );
  Normals.Contour( DarkGreen, THIN );
  Surf.DrawStrictionCurve( Red, THICK );
  // the moving line and its central point, with the normal there
  Surf.DrawGenerator( Blue, U, VERY_THICK );
  P3d C = Surf.CentralPoint( U );
  Normals.DrawGenerator( DarkGreen, U, THICK );
  C.Mark( Red, 0.25, 0.12 );
}

void Scene::Animate( )
{
  U += 2 * PI / 180;
  if ( U > 2 * PI )
    U -= 2 * PI;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 30, 22, 18 );
    ParallelLight( 1, 2, 3 );
  }
}
