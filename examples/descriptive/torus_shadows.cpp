// torus_shadows: handbook Figure 1.8 live — the torus of the points that see AB under a constant
// angle (torus_as_locus2) above a floor, in the sun. It casts its shadow on the floor and on
// itself; the black curve on it is the self-shadow boundary, where the light rays touch the
// surface (normal ⟂ ray), which parts its lit side from the side turned away. The handbook made
// this picture with POV-Ray; here the renderers cast the shadows (a shadow map in the window and
// the PNG; in SVG, PDF and EPS exact polygons: the shadow on the floor, and the torus cut into
// its lit part, its side turned away and its shadow on itself). The sun turns slowly; C runs on
// the torus' edge.
#include "opengeom.h"

P3d A, B, C, M;
Circ3d CircumCircle;
PulsingReal Phi;  // where C is on the circumcircle (degrees), as in torus_as_locus2
SurfOfRevol Torus;
Poly3d Floor;
Real Sun;  // the sun's azimuth (degrees)

void Scene::Init( )
{
  A( -4, 3, -3 );
  B( 4, 0, 3 );
  C( 3, 0, 5 );
  CircumCircle.Def( Black, A, B, C, 100 );
  M = CircumCircle.GetCenter( );
  Phi.Def( 160, 2, 142, 354, LINEAR );
  Circ3d meridian_circle;
  meridian_circle.Def( Red, A, C, B, 60 );
  CubicSpline3d m;
  meridian_circle.Copy( m, 2, 38 );
  Torus.Def( Yellow, false, 60, m, 5, 250, StrL3d( A, B ) );
  const Real z = -8.5;
  Floor.Def( LightGray, { P3d( -16, -16, z ), P3d( 16, -16, z ), P3d( 16, 16, z ), P3d( -16, 16, z ) } );
  Sun = 60;
  CastShadows( );
  ParallelLight( cos( Arc( Sun ) ), sin( Arc( Sun ) ), 1.6 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Floor.Shade( );  // larger than the picture: the torus is what it is about
  Essential( true );
  Torus.Shade( SMOOTH, REFLECTING );
  DrawSelfShadowBoundary( Torus, ShadowLight::Parallel( LightDirection( ) ), Black, MEDIUM );
  Torus.GetAxis( ).Draw( Black, -3, A.Distance( B ) + 3, MEDIUM );
  StraightLine3d( Green, A, C, MEDIUM, 0.05 );
  StraightLine3d( Green, B, C, MEDIUM, 0.05 );
  CircumCircle.Draw( THIN );
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  C.Mark( Green, 0.2, 0.1 );
  Essential( false );
}

void Scene::Animate( )
{
  C = CircumCircle.PointOnCircle( Phi.Next( ) );
  Sun += 0.5;
  ParallelLight( cos( Arc( Sun ) ), sin( Arc( Sun ) ), 1.6 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 28, 18, 12 );
    ChangeTarget( 0, 0, -1.5 );
    ZoomOut( 1.2 );
  }
}
