// confocal_quadrics: the quadrics x²/(a²−λ) + y²/(b²−λ) + z²/(c²−λ) = 1 with common focal conics
// (the ellipse in z = 0 and the hyperbola in y = 0, black). Through each point P pass three of
// them — an ellipsoid, a hyperboloid of one sheet and one of two sheets — and their normals at P
// are mutually perpendicular (handbook 3.2, Example 3.14; compare "confocal_conics.cpp"). P moves;
// the ellipsoid is cut open to show the others.
#include "opengeom.h"

const Real A = 6, B = 4.5, C = 2.5;
ConfocalQuadrics Family;
Ellipsoid E;
HyperboloidOfOneSheet H1;
HyperboloidOfTwoSheets H2a, H2b;
L3d FocalEllipse, FocalHyperbola1, FocalHyperbola2;
Real T;

P3d PointP( Real t )
{
  return P3d( 3.2 * cos( t ) + 0.4, 2.2 * sin( t ) + 0.3, 1.2 + 0.6 * sin( 2 * t ) );
}

void DefMembers( )
{
  P3d p = PointP( T );
  std::array<Real, 3> l = Family.Through( p );
  E = Family.EllipsoidMember( Yellow, l[ 0 ] );
  E.v1 = 0.3 * PI;  // cut open
  E.v2 = 1.9 * PI;
  H1 = Family.OneSheetMember( Green, l[ 1 ], 1.0 );
  H2a = Family.TwoSheetsMember( LightBlue, l[ 2 ], 0.9, 1 );
  H2b = Family.TwoSheetsMember( LightBlue, l[ 2 ], 0.9, -1 );
}

void Scene::Init( )
{
  Family.Def( A, B, C );
  // the focal conics: x²/(a²−c²) + y²/(b²−c²) = 1 in z = 0, x²/(a²−b²) − z²/(b²−c²) = 1 in y = 0
  std::vector<P3d> ellipse, hyperbola1, hyperbola2;
  for ( int i = 0; i <= 200; i++ )
  {
    Real t = 2 * PI * i / 200, s = -1.2 + 2.4 * i / 200;
    ellipse.push_back( P3d( sqrt( A * A - C * C ) * cos( t ), sqrt( B * B - C * C ) * sin( t ), 0 ) );
    hyperbola1.push_back( P3d( sqrt( A * A - B * B ) * cosh( s ), 0, sqrt( B * B - C * C ) * sinh( s ) ) );
    hyperbola2.push_back( P3d( -sqrt( A * A - B * B ) * cosh( s ), 0, sqrt( B * B - C * C ) * sinh( s ) ) );
  }
  FocalEllipse.Def( Black, ellipse );
  FocalHyperbola1.Def( Black, hyperbola1 );
  FocalHyperbola2.Def( Black, hyperbola2 );
  T = 0.6;
  DefMembers( );
  AllowRestart( );
}

void Scene::Draw( )
{
  E.Shade( SMOOTH, REFLECTING );
  E.Contour( DarkGray, THIN );
  H1.Shade( SMOOTH, REFLECTING );
  H1.Contour( DarkGreen, THIN );
  H2a.Shade( SMOOTH, REFLECTING );
  H2b.Shade( SMOOTH, REFLECTING );
  FocalEllipse.Draw( THICK );
  FocalHyperbola1.Draw( THICK );
  FocalHyperbola2.Draw( THICK );
  // the three normals at P
  P3d p = PointP( T );
  P2d pe = E.ParametersOf( p ), p1 = H1.ParametersOf( p );
  P2d p2 = ( p.x > 0 ? H2a : H2b ).ParametersOf( p );
  StraightLine3d( Orange, p, p + 2.5 * E.Normal( pe.x, pe.y ), VERY_THICK, 0.05 );
  StraightLine3d( DarkGreen, p, p + 2.5 * H1.Normal( p1.x, p1.y ), VERY_THICK, 0.05 );
  StraightLine3d( Blue, p, p + 2.5 * ( p.x > 0 ? H2a : H2b ).Normal( p2.x, p2.y ), VERY_THICK, 0.05 );
  p.Mark( Red, 0.25, 0.12 );
}

void Scene::Animate( )
{
  T += 2 * PI / 240;
  DefMembers( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 30, 24, 20 );
    ParallelLight( 2, 1, 3 );
  }
}
