// drilled_block: a machined part — a block with four bores (two counterbored), a slot milled
// across its top, a cross bore and a chamfered edge, each cut a Boolean difference; the machined
// faces keep the tools' colour, shaded with contour (handbook chapter 4).
#include "opengeom.h"

Solid Part;

// A cylinder of radius r about the vertical line through ( x, y ), from z0 to z1.
Solid Bore( Real x, Real y, Real r, Real z0, Real z1 )
{
  RegPrism p;
  p.Def( LightOrange, r, z1 - z0, 48, SOLID, StrL3d( P3d( x, y, z0 ), Zdir ) );
  Solid s;
  s.Def( p );
  return s;
}

void Scene::Init( )
{
  Box block, slot, chamfer;
  block.Def( LightGray, P3d( -5, -3, 0 ), P3d( 5, 3, 2.5 ) );
  Part.Def( LightGray, block );
  for ( int i = -1; i <= 1; i += 2 )
    for ( int j = -1; j <= 1; j += 2 )
    {
      Part -= Bore( 3.6 * i, 1.8 * j, 0.45, -1, 4 );
      if ( j > 0 )
        Part -= Bore( 3.6 * i, 1.8 * j, 0.8, 1.9, 4 );  // counterbore
    }
  slot.Def( LightOrange, P3d( -6, -0.6, 1.6 ), P3d( 6, 0.6, 3 ) );
  Solid s;
  s.Def( LightOrange, slot );
  Part -= s;
  // The cross bore along y, under the slot.
  RegPrism cross;
  cross.Def( LightOrange, 0.5, 8, 48, SOLID, StrL3d( P3d( 0, -4, 0.8 ), Ydir ) );
  s.Def( cross );
  Part -= s;
  // A chamfer: a box turned by 45° about the front top edge.
  chamfer.Def( LightOrange, P3d( -6, -0.5, -0.5 ), P3d( 6, 0.5, 0.5 ) );
  s.Def( LightOrange, chamfer );
  s.Rotate( Xaxis, 45 );
  s.Translate( 0, -3, 2.5 );
  Part -= s;
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 14, -20, 16 );
    ZoomIn( 1.45 );
    ParallelLight( 1, -2, 3 );
  }
}

void Scene::Draw( )
{
  Part.ShadeWithContour( Black, MEDIUM );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
