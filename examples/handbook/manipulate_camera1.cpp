// manipulate_camera1: the camera changed frame by frame in Projection::Def — turned, lifted,
// zoomed, and the light turned; a compass in perspective, and after a restart a cardan joint in
// normal projection (handbook 3.2, Figure 3.3). The handbook's .llz models are replaced by
// opengeom's own (examples/data, made by scripts/make_models.py).
#include "opengeom.h"

Cad3Data Obj;
Box B;
Boolean UseOrthoProj = true;

void Scene::Init( )
{
  UseOrthoProj = !UseOrthoProj;
  Obj.Delete( );
  Obj.Def( 10 );
  if ( UseOrthoProj )
  {
    Obj.ReadNewMember( "kardan_complete.stl", 0.08 );
    Obj.Translate( -5 * Xdir );
  }
  else
  {
    Obj.ReadNewMember( "compass.ply", 0.08 );
    Obj.Rotate( Zaxis, 75 );
  }
  Obj.Translate( 6, -2, 0.5 );
  Obj.SetAllColors( LightGray );
  B.Def( Yellow, P3d( -8, -4, -0.5 ), P3d( 8, 4, 0 ) );
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    if ( UseOrthoProj )
      DefaultOrthoProj( 18, 18, 12 );
    else
      DefaultCamera( 18, 18, 12 );
    ZoomOut( 1.4 );  // the handbook zooms in by 1.3: its lens is wider than ours
    ParallelLight( 1, 2, 3 );
  }
  else
  {
    int f = ( FrameNum( ) - 1 ) % 120;
    if ( f < 60 )
      RotateHorizontally( 2 );
    else if ( f < 70 )
      RotateVertically( 2 );
    else if ( f < 80 )
      ZoomIn( 1.02 );
    else if ( f < 90 )
      ZoomOut( 1.02 );
    else if ( f < 100 )
      RotateVertically( -2 );
    else
      LightDirection.Rotate( Zaxis, 5 );
  }
}

void Scene::Draw( )
{
  B.Shade( );
  Obj.Shade( );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
