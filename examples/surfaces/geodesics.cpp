// geodesics: fans of geodesics from one point of a torus and of an ellipsoid, growing frame by
// frame (traced once, shown up to the length reached) — the straightest curves of a surface, integrated from the Christoffel symbols. On the
// torus some wind round the hole, others are caught on the outside (Clairaut: ρ cos ψ stays
// constant along each).
#include "opengeom.h"

Torus Ring;
Ellipsoid Egg;
std::vector<SurfacePath> OnRing, OnEgg;
Real Length;

void Trace( )
{
  OnRing.clear( );
  OnEgg.clear( );
  for ( int k = 0; k < 12; k++ )
  {
    Real a = 2 * PI * k / 12 + 0.1;
    OnRing.push_back( Ring.Geodesic( P2d( 0.4, 0.2 ), V2d( cos( a ) / 5, sin( a ) ), 40, 1e-9 ) );
    OnEgg.push_back( Egg.Geodesic( P2d( 0.3, 1.0 ), V2d( sin( a ), cos( a ) ), 40, 1e-9 ) );
  }
}

// The part of a path up to the arc length `length`.
void DrawUpTo( const SurfacePath &path, const Color &col, Real length )
{
  SurfacePath part = path;
  size_t n = 0;
  while ( n < path.arc.size( ) && path.arc[n] <= length )
    n++;
  part.points.resize( n );
  part.Draw( col, MEDIUM );
}

void Scene::Init( )
{
  Ring.Def( Yellow, P3d( -7, 0, 0 ), 4, 1.6, 80, 40 );
  Egg.Def( LightBlue, 4.5, 3, 2, 40, 80 );
  Egg.Translate( 7, 0, 0 );
  Length = 1;
  Trace( );
  AllowRestart( );
}

void Scene::Draw( )
{
  Ring.Shade( SMOOTH, REFLECTING );
  Ring.Contour( Black, MEDIUM );
  Egg.Shade( SMOOTH, REFLECTING );
  Egg.Contour( Black, MEDIUM );
  for ( size_t i = 0; i < OnRing.size( ); i++ )
  {
    DrawUpTo( OnRing[i], Red, Length );
    DrawUpTo( OnEgg[i], DarkGreen, Length );
  }
  Ring.Point( 0.4, 0.2 ).Mark( Black, 0.2 );
  Egg.Point( 0.3, 1.0 ).Mark( Black, 0.2 );
}

void Scene::Animate( )
{
  Length += 0.25;
  if ( Length > 40 )
    Length = 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 3.75, -31.25, 21.25 );  // far enough for the torus and the ellipsoid side by side
    ParallelLight( 1, -2, 3 );
  }
}
