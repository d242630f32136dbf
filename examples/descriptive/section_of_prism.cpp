// section_of_prism: a regular hexagonal prism standing on π1 is cut by a plane ε normal to the
// frontal plane π2 — in the front view ε is the line e''. The section polygon lies on e'' in the
// front view, on the prism's outline in the top view; the side view shows it foreshortened and an
// auxiliary view on a plane parallel to ε (its ground line x24 parallel to e'') shows its true
// shape. Drawn is the part of the prism below ε, hidden edges dashed; ε rocks (handbook 5.1).
#include "opengeom.h"

MongeSheet Sheet;
Real Phi;

void Scene::Init( )
{
  Sheet.Def( 0, 1 );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // the prism: circumradius 2.6, height 6.5, axis through (−8, −3.2)
  std::vector<P2d> base;
  for ( int i = 0; i < 6; i++ )
    base.push_back( P2d( -8 + 2.6 * cos( Arc( 60 * i + 15 ) ), -3.2 + 2.6 * sin( Arc( 60 * i + 15 ) ) ) );
  Polyhedron prism;
  prism.DefPrism( LightGray, base, 6.5 );
  // ε: through (−8, *, 3.8), normal (−sin α, 0, cos α) — a front-projecting plane
  const Real alpha = 25 + 12 * sin( Arc( Phi ) );
  const Plane eps( P3d( -8, -3.2, 3.8 ), V3d( -sin( Arc( alpha ) ), 0, cos( Arc( alpha ) ) ) );
  const std::vector<std::vector<P3d>> section = SectionWithPlane( prism, eps );
  prism.CutByPlane( eps );

  // the section polygon, filled, in the three views
  const MongeView *views[3] = { &Sheet.Top( ), &Sheet.Front( ), &Sheet.Side( ) };
  for ( const auto &loop : section )
    for ( int k = 0; k < 3; k++ )
    {
      std::vector<P2d> image;
      for ( const P3d &p : loop ) image.push_back( views[ k ]->Image( p ) );
      Poly2d poly;
      poly.Def( Color( 1, 0.85f, 0.6f ), ( int ) image.size( ), image.data( ), FILLED );
      poly.Draw( 0 );
    }
  HiddenLines hidden;
  hidden.Add( prism, Black, THICK );
  Sheet.Draw( hidden, true, HIDDEN_DASHED, MEDIUM );

  // e'' in the front view and the auxiliary view on a plane parallel to ε
  const V2d along( cos( Arc( alpha ) ), sin( Arc( alpha ) ) );
  const P2d e0 = Sheet.Front( ).Image( P3d( -8, 0, 3.8 ) );
  StraightLine2d( Red, e0 - 6.5 * along, e0 + 6.5 * along, MEDIUM );
  PrintString( Red, ( e0 + 6.8 * along ).x, ( e0 + 6.8 * along ).y, "e''" );
  const StrL2d x24( e0 + 1.5 * along.Normal( ), along );
  x24.Draw( Black, -6, 8, MEDIUM );
  PrintString( Black, x24.InBetweenPoint( 8.3 ).x, x24.InBetweenPoint( 8.3 ).y, "x24" );
  const MongeView view4 = Sheet.Front( ).Auxiliary( x24 );  // the new view beyond x24
  for ( const auto &loop : section )
  {
    std::vector<P2d> image;
    for ( const P3d &p : loop ) image.push_back( view4.Image( p ) );
    Poly2d poly;
    poly.Def( Orange, ( int ) image.size( ), image.data( ), FILLED );
    poly.Draw( THICK );
    // ordinates from e'' normal to x24
    for ( const P3d &p : loop )
      StraightLine2d( LightGray, Sheet.Front( ).Image( p ), view4.Image( p ), THIN );
    PrintString( Black, image[ 0 ].x + 0.5, image[ 0 ].y + 0.5, "true shape" );
  }
  Sheet.DrawGroundLines( Black, -15, 11, -10, 9 );
  PrintString( Black, -15, -11, "section of a hexagonal prism by a front-projecting plane, angle %.1f deg", alpha );
}

void Scene::Animate( )
{
  Phi += 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -16.0, 13.0, -11.5, 14.0 );
  }
}
