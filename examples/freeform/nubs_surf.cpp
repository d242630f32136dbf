// nubs_surf: a B-spline surface (NUBS_Surf) of class C² along the rings and C¹ along the ribs,
// closed round its axis: the net repeats periodically over uniform knots, as a closed NUBS3d
// does. Every 25 frames a knot is inserted in the middle of the longest u-span (Boehm's
// algorithm): the net gains a row and approaches the surface, which stays the same (spline
// surfaces, end of chapter 3).
#include "opengeom.h"

NUBS_Surf Surf;
int Insertions;

void DefSurface( )
{
  const int Rows = 5, Cols = 8;
  std::vector<std::vector<P3d>> net( Rows );
  for ( int i = 0; i < Rows; i++ )
    for ( int j = 0; j < Cols; j++ )
    {
      const Real phi = 2 * PI * j / Cols, r = 3 + 1.5 * cos( 2.1 * i ) + ( j % 2 ? 0.8 : 0 );
      net[i].push_back( P3d( r * cos( phi ), r * sin( phi ), 3.0 * i - 6 ) );
    }
  Surf.Def( LightBlue, 60, 81, net, 1, 2, false, true );
  Insertions = 0;
}

void Scene::Init( )
{
  DefSurface( );
  AllowRestart( );
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.Contour( Black, MEDIUM );
  Surf.DrawControlNet( Blue, THIN );
  Surf.MarkControlPoints( Blue, 0.15, 0.1 );
  PrintString( Black, -13, 9, "NUBS_Surf: orders %d x %d, %d x %d control points, closed in v", Surf.GetOrderU( ),
               Surf.GetOrderV( ), Surf.GetPointNumU( ), Surf.GetPointNumV( ) );
}

void Scene::Animate( )
{
  if ( FrameNum( ) % 25 == 0 )
  {
    if ( Insertions == 6 )
      DefSurface( );
    else
    {
      int best = 0;
      for ( int i = 0; i + 1 < Surf.GetKnotNumU( ); i++ )
        if ( Surf.GetKnotU( i + 1 ) - Surf.GetKnotU( i ) > Surf.GetKnotU( best + 1 ) - Surf.GetKnotU( best ) )
          best = i;
      Surf.InsertKnotU( 0.5 * ( Surf.GetKnotU( best ) + Surf.GetKnotU( best + 1 ) ) );
      Insertions++;
    }
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 26, 20, 14 );
}
