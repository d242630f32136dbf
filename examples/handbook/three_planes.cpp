// three_planes: a triangle and two circles in space, their supporting planes' common point and
// their mutual intersection segments (handbook 3.1, Example 3.1, Figure 3.1).
#include "opengeom.h"

RegPoly3d R[3]; // Three regular polygons,
Plane Eps[3]; // their supporting planes,
P3d S; // and their intersection point.

// array of colors for the three polygons
const Color Col[3] = { Yellow, Blue, Pink };

void Scene::Init( )
{
  // Define the three polygons...
  int n[3] = { 3, 100, 100 };
  int i;
  for ( i = 0; i < 3; i++ )
  {
    R[i].Def( Col[i], P3d( 16 - 3 * i, 0, 0 ), Zaxis, n[i] );
    R[i].Translate( -3, 3, 1 );
  }
  // ...and bring them in a good position:
  R[0].Translate( 4, -6, 0 );
  R[1].Rotate( Zaxis, 30 );
  R[1].Rotate( Xaxis, 70 );
  R[2].Rotate( Zaxis, -50 );
  R[2].Rotate( Yaxis, -55 );

  // Define the supporting planes of the polygons...
  for ( i = 0; i < 3; i++ )
    Eps[i].Def( R[i][1], R[i][2], R[i][3] );

  // and intersect them:
  if ( !Eps[2].SectionWithTwoOtherPlanes( Eps[0], Eps[1], S ) )
    Write( "no common point" );
}

void Scene::Draw( )
{
  int i, j;
  // Shade the polygons...
  for ( i = 0; i < 3; i++ )
    R[i].ShadeWithContour( Black, THICK );
  // ...determine the end points of their mutual intersecting line segments:
  P3d S1, S2;
  for ( i = 0; i < 2; i++ )
    for ( j = i + 1; j < 3; j++ )
      if ( R[i].SectionWithOtherPoly3d( R[j], S1, S2 ) )
        StraightLine3d( Black, S1, S2, THICK, 1e-2 );
  // Mark their intersection point. Zbuffer( false ) guarantees that it is always visible.
  Zbuffer( false );
  S.Mark( Red, 0.3 );
  Zbuffer( true );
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
    DefaultCamera( 40, 30, 20 );
  }
}
