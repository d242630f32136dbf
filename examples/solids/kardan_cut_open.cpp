// kardan_cut_open: the cardan joint of the handbook's Cad3Data examples (manipulate_camera1) made
// a solid — its overlapping parts united — and cut open by subtracting a box, so the cut faces show
// the inside of shafts, forks and cross in red (handbook chapter 4).
#include "opengeom.h"

Cad3Data Model;
Solid Kardan, Cut;

void Scene::Init( )
{
  Model.Delete( );
  Model.Def( 1 );
  Model.ReadNewMember( "kardan_complete.stl", 0.08 );
  Model.SetAllColors( LightGray );
  Kardan.Def( Model );
  // The box takes away the quarter in front of the joint's axis, above its middle plane.
  Box corner;
  corner.Def( Red, P3d( -6, -3, 1.12 ), P3d( 6, 0, 4 ) );
  Solid box;
  box.Def( Red, corner );
  Cut = Kardan - box;
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 12, -14, 9 );
    ChangeTarget( 0, 0, 1 );
    ZoomIn( 1.35 );
    ParallelLight( 1, -2, 3 );
  }
  else
    RotateHorizontally( 1 );
}

void Scene::Draw( )
{
  Cut.ShadeWithContour( Black, THIN );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
