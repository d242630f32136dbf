// rocking_horse: a rocking horse of a few thousand vertices rocks harmonically, rolling on its
// rockers without slipping (handbook 3.2, Example 3.3, Figure 3.5). The handbook moves it with
// OpenGL matrices and a display list; here each frame shades a moved copy — copying and turning
// the vertices costs microseconds — so the same picture reaches every output format. The horse
// is opengeom's own model (examples/data/rocking_horse.obj): its rockers are arcs of radius 6
// about the line y-parallel through ( 0, 0, 6 ).
#include "opengeom.h"

Cad3Data Horse;
PulsingReal Angle;
Box Floor;
const Real RockerRadius = 6;

void Scene::Init( )
{
  Horse.Delete( );
  Horse.ReadNewMember( "rocking_horse.obj" );
  Horse.SetAllColors( Brown );
  Angle.Def( 0, 2, 25, -25, HARMONIC );
  Floor.Def( LightGray, P3d( -6, -3, -0.1 ), P3d( 6, 3, 0 ) );
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 7, 9, 5 );
    ChangeTarget( 0, 0, 1.5 );  // the middle of the horse, not its floor
    ZoomIn( 1.9 );  // our horse is smaller than the handbook's
    SetDepthRange( -8, 8 );
    ParallelLight( 3, 5, 3 );
  }
}

void Scene::Draw( )
{
  Real t = Angle( );
  // Turning about the rockers' axis by t and moving that axis by the rolled arc length keeps
  // the rockers touching the floor.
  Cad3Data rocked = Horse;
  rocked.Rotate( StrL3d( P3d( 0, 0, RockerRadius ), Ydir ), t );
  rocked.Translate( RockerRadius * Arc( t ), 0, 0 );
  Floor.Shade( );
  rocked.Shade( ALL_FACES );
}

void Scene::Animate( )
{
  Angle.Next( );
}

void Scene::CleanUp( )
{
}
