// rat_bezier_surface: an octant of the unit sphere is exactly a rational biquadratic Bézier patch
// (left): the quarter circle turned through 90°, each weight the product of the circle's
// weights 1, √2/2, 1. With all weights 1 the same net gives a polynomial patch (right) that only
// approximates it: the red circle arcs (drawn through the surfaces) are the rational patch's
// borders and lie inside the polynomial one, whose border curves are parabolas (spline
// surfaces, end of chapter 3).
#include "opengeom.h"

RatBezierSurface Exact;
BezierSurface Approx;
const Real R = 5, Gap = 6.5;

// The exact circle arcs of the octant's border, moved by `shift`.
void DrawArcs( const V3d &shift )
{
  for ( int k = 0; k < 3; k++ )
  {
    P3d prev;
    for ( int s = 0; s <= 60; s++ )
    {
      const Real t = PI / 2 * s / 60;
      P3d p = k == 0 ? P3d( R * cos( t ), R * sin( t ), 0 )
            : k == 1 ? P3d( R * cos( t ), 0, R * sin( t ) )
                     : P3d( 0, R * cos( t ), R * sin( t ) );
      p = p + shift;
      if ( s > 0 )
        StraightLine3d( Red, prev, p, THICK, 0.02 );
      prev = p;
    }
  }
}

void Scene::Init( )
{
  const Real s = sqrt( 0.5 );
  const Real c[3][2] = { { 1, 0 }, { 1, 1 }, { 0, 1 } };  // quarter circle (radius, height)
  const Real w[3] = { 1, s, 1 };
  P3d Net[3][3];
  Real W[3][3];
  for ( int i = 0; i < 3; i++ )
    for ( int j = 0; j < 3; j++ )
    {
      Net[i][j]( R * c[j][0] * c[i][0], R * c[j][0] * c[i][1], R * c[j][1] );
      W[i][j] = w[i] * w[j];
    }
  Exact.Def( Yellow, 31, 31, Net, W );
  Approx.Def( Orange, 31, 31, Net );
  Exact.Translate( 0, -Gap, 0 );
  Approx.Translate( 0, Gap, 0 );
}

void Scene::Draw( )
{
  Exact.Shade( SMOOTH, REFLECTING );
  Approx.Shade( SMOOTH, REFLECTING );
  Exact.DrawControlNet( Blue, THIN );
  Approx.DrawControlNet( Blue, THIN );
  Exact.MarkControlPoints( Blue, 0.15, 0.1 );
  Approx.MarkControlPoints( Blue, 0.15, 0.1 );
  Zbuffer( false );
  DrawArcs( V3d( 0, -Gap, 0 ) );
  DrawArcs( V3d( 0, Gap, 0 ) );
  Zbuffer( true );
  // How far the polynomial patch strays from the sphere.
  Real worst = 0;
  for ( int i = 0; i <= 20; i++ )
    for ( int j = 0; j <= 20; j++ )
    {
      const Real d = fabs( Approx.SurfacePoint( i / 20.0, j / 20.0 ).Distance( Origin ) - R );
      if ( d > worst )
        worst = d;
    }
  PrintString( Black, -13, 8.5, "rational Bezier patch: on the sphere" );
  PrintString( Black, 3, 8.5, "integral, same net: off by up to %.3f", worst );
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
    // looking at the middle of the two octants (x, z from 0 to 5, y from -6.5 to 11.5), so that
    // they sit in the middle of the picture below the text
    DefaultCamera( 33.8, 13.5, 20.9 );
    ChangeTarget( 2.5, 2.5, 2.5 );
  }
}
