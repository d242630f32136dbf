// monkey_saddle: the graph of z = x³ − 3xy², a saddle with room for a monkey's tail, coloured by
// its Gaussian curvature (blue negative, white zero, with the legend): negative everywhere but at
// the flat point in the middle, where the curvature is zero.
#include "opengeom.h"

FunctionGraph Saddle;

Real Monkey( Real x, Real y )
{
  return 0.008 * ( x * x * x - 3 * x * y * y );
}

void Scene::Init( )
{
  Saddle.Def( Yellow, Monkey, 90, 90, -7, 7, -7, 7 );
}

void Scene::Draw( )
{
  Saddle.ShadeByCurvature( CurvatureKind::Gaussian );
  Saddle.Contour( Black, MEDIUM );
  Saddle.WireFrame( DarkGray, THIN, 10 );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // far enough for the corners at height ±5.5, and looking a little below the flat point so
    // that the lower corner in front stays in the picture
    DefaultCamera( 29.9, 23, 24.3 );
    ChangeTarget( 0, 0, -1 );
    ParallelLight( 1, 2, 3 );
  }
}
