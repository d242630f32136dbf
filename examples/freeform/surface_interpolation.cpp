// surface_interpolation: a NUBS surface of class C² through a 7 × 9 grid of data points
// (global interpolation, chord-length parameters averaged over the rows and columns). One data
// point rises and falls; the surface is interpolated anew in every frame and always passes
// through all the points — its control net, in blue, does not (spline surfaces, end of chapter 3).
#include "opengeom.h"

const int Rows = 7, Cols = 9;
std::vector<std::vector<P3d>> Data;
NUBS_Surf Surf;
PulsingReal Height;

void Interpolate( )
{
  Surf.DefInterpolating( LightGreen, 49, 65, Data, 2, 2, CHORD_LENGTH );
}

void Scene::Init( )
{
  Data.assign( Rows, std::vector<P3d>( ) );
  for ( int i = 0; i < Rows; i++ )
    for ( int j = 0; j < Cols; j++ )
    {
      const Real x = 2.0 * i - 6, y = 1.6 * j - 6.4;
      Data[i].push_back( P3d( x, y, 2 * sin( 0.5 * x ) * cos( 0.4 * y ) ) );
    }
  Height.Def( Data[4][3].z, 0.08, -2.5, 3, HARMONIC );
  Interpolate( );
  AllowRestart( );
}

void Scene::Draw( )
{
  Surf.Shade( SMOOTH, REFLECTING );
  Surf.DrawControlNet( Blue, THIN );
  // The parameter lines through the data points.
  for ( int i = 0; i < Rows; i++ )
    Surf.ULine( DarkGreen, Surf.GetInterpolationParameterU( i ), THIN );
  for ( int j = 0; j < Cols; j++ )
    Surf.VLine( DarkGreen, Surf.GetInterpolationParameterV( j ), THIN );
  for ( int i = 0; i < Rows; i++ )
    for ( int j = 0; j < Cols; j++ )
      Data[i][j].Mark( i == 4 && j == 3 ? Red : Black, 0.15, 0.1 );
  PrintString( Black, -13, 9, "C2 surface through %d x %d points (global interpolation)", Rows, Cols );
}

void Scene::Animate( )
{
  Data[4][3].z = Height.Next( );
  Interpolate( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 18, -20, 14 );
}
