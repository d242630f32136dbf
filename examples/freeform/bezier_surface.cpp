// bezier_surface: a bicubic Bézier patch with its control net. One inner control point swings up
// and down; the patch follows it, bulging only near it, and keeps its border curves, which depend
// on the border points of the net alone (spline surfaces, end of chapter 3).
#include "opengeom.h"

BezierSurface Patch;
P3d Net[4][4];
PulsingReal Height;
const int I = 1, J = 2;  // the moving control point

void Scene::Init( )
{
  for ( int i = 0; i < 4; i++ )
    for ( int j = 0; j < 4; j++ )
    {
      // A dome: the border of the net low, its inner points high, so that the net shows above
      // the patch (which lies in the net's convex hull).
      const bool border = i == 0 || i == 3 || j == 0 || j == 3;
      Net[i][j]( 3 * i - 4.5, 3 * j - 4.5, border ? 0.8 * sin( 1.3 * i + j ) : 4 );
    }
  Height.Def( Net[I][J].z, 0.1, 0.5, 6.5, HARMONIC );
  Patch.Def( Yellow, 41, 41, Net );
  AllowRestart( );
}

void Scene::Draw( )
{
  Patch.Shade( SMOOTH, REFLECTING );
  Patch.Contour( Black, MEDIUM );
  // The border curves: the Bézier curves of the net's border polygons.
  Patch.ULine( Black, 0, MEDIUM );
  Patch.ULine( Black, 1, MEDIUM );
  Patch.VLine( Black, 0, MEDIUM );
  Patch.VLine( Black, 1, MEDIUM );
  Patch.DrawControlNet( Blue, THIN );
  Patch.MarkControlPoints( Blue, 0.15, 0.1 );
  Patch.GetControlPoint( I, J ).Mark( Red, 0.3, 0.2 );
  PrintString( Black, -13, 9, "bicubic Bezier patch: 4 x 4 control points" );
  PrintString( Red, -13, 8, "control point (%d, %d) at height %.2f", I, J, Patch.GetControlPoint( I, J ).z );
}

void Scene::Animate( )
{
  P3d P = Patch.GetControlPoint( I, J );
  P.z = Height.Next( );
  Patch.SetControlPoint( I, J, P );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 18, -15, 12 );
}
