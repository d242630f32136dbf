// section_of_solid: a horizontal plane sweeps through a hollow vase with a handle; below the plane
// the solid is shown, its cut face shaded yellow, the section's polygons outlined (handbook
// chapter 4: sections of solids).
#include "opengeom.h"

Solid Vase;
PulsingReal Height;
P3d Lo, Hi;

void Scene::Init( )
{
  // The vase: a profile turned about z, hollowed by a smaller one, with a torus as handle.
  L2d outer, inner;
  outer.Def( Black, std::vector< P2d >{ P2d( 0, 0 ), P2d( 2, 0 ), P2d( 2.6, 1.2 ), P2d( 2.4, 2.6 ),
                                        P2d( 1.4, 4 ), P2d( 1.3, 5 ), P2d( 1.8, 6 ), P2d( 0, 6 ) } );
  inner.Def( Black, std::vector< P2d >{ P2d( 0, 0.4 ), P2d( 1.7, 0.4 ), P2d( 2.2, 1.3 ), P2d( 2.0, 2.5 ),
                                        P2d( 1.05, 3.9 ), P2d( 0.95, 5 ), P2d( 1.4, 6.5 ), P2d( 0, 6.5 ) } );
  Solid body, cavity;
  body.DefByRevolution( LightBlue, outer, 96 );
  cavity.DefByRevolution( LightBlue, inner, 96 );
  Torus handle;
  handle.Def( LightBlue, Origin, 1.2, 0.3 );
  handle.Rotate( Xaxis, 90 );
  handle.Translate( 2.4, 0, 3.4 );
  Solid h;
  h.Def( LightBlue, handle, MeshTolerance::Length( 0.01 ) );
  Vase = ( body + h ) - cavity;
  Vase.GetBoundingBox( Lo, Hi );
  Height.Def( 3.6, 0.05, 0.1, 5.9, HARMONIC );  // from the handle, down and up again
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 16, -20, 16 );
    ChangeTarget( 0.5, 0, 2.5 );
    ZoomIn( 1.5 );
    ParallelLight( 1, -2, 3 );
  }
}

void Scene::Draw( )
{
  // The half-space below the plane, as a yellow box: the cut faces take its colour.
  Box below;
  below.Def( Yellow, P3d( Lo.x - 1, Lo.y - 1, Lo.z - 1 ), P3d( Hi.x + 1, Hi.y + 1, Height( ) ) );
  Solid halfspace;
  halfspace.Def( Yellow, below );
  Solid part = Vase * halfspace;
  part.ShadeWithContour( Black, THIN );
  SolidSection cut = Vase.SectionWithPlane( Plane( P3d( 0, 0, Height( ) ), Zdir ) );
  cut.Draw( DarkRed, THICK );
  // The plane's trace: a square frame about the vase.
  Poly3d frame;
  frame.Def( Gray, std::vector< P3d >{ P3d( -3.4, -3.2, Height( ) ), P3d( 4.4, -3.2, Height( ) ), P3d( 4.4, 3.2, Height( ) ),
                                       P3d( -3.4, 3.2, Height( ) ) }, EMPTY );
  frame.Draw( THIN );
}

void Scene::Animate( )
{
  Height.Next( );
}

void Scene::CleanUp( )
{
}
