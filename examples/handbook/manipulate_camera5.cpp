// manipulate_camera5: the teddy rotated and translated until it touches the floor in three points
// (handbook 3.2, Figure 3.4): three rotations about the axes, applied at once as one matrix
// product, as the handbook recommends for objects of many vertices. The teddy is opengeom's own
// model (examples/data/teddy.off), stored askew so that the handbook's angles seat it.
#include "opengeom.h"

Cad3Data Teddy;
Box B;

void Scene::Init( )
{
  Teddy.Delete( );
  Teddy.Def( 10 );
  Teddy.ReadNewMember( "teddy.off", 0.08 );
  // The same as Teddy.Rotate( Zaxis, 60 ); Teddy.Rotate( Xaxis, 97 ); Teddy.Rotate( Zaxis, 50 ):
  RotMatrix z1, x, z2;
  z1.Def( Arc( 60 ), Zdir );
  x.Def( Arc( 97 ), Xdir );
  z2.Def( Arc( 50 ), Zdir );
  Teddy.MatrixMult( z2 * x * z1 );  // column vectors: the first rotation stands on the right
  Teddy.Translate( -1, 0, 1.61 );
  Teddy.SetAllColors( Brown );
  // (The listing's floor reads P3d( -6, -4, -?6.5 ); a thin floor below z = 0 is meant.)
  B.Def( Gray, P3d( -6, -4, -0.5 ), P3d( 4, 4, 0 ) );
  AllowRestart( );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 18, 18, 12 );
    ZoomIn( 1.3 );
    ParallelLight( 1, 2, 3 );
  }
}

void Scene::Draw( )
{
  B.Shade( );
  Teddy.Shade( );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
