// true_length: the true length of a segment AB by an auxiliary view — a new image plane π4
// normal to π1 and parallel to AB; its ground line x14 is drawn parallel to the top view A'B',
// the new images lie on ordinates normal to x14, at the heights of A and B (measured from x12 in
// the front view). A4B4 shows AB in true length, and its angle with x14 is AB's slope against
// π1. B moves (handbook 5.1, descriptive geometry).
#include "opengeom.h"

MongeSheet Sheet;
P3d A, B;
Real Phi;

void Scene::Init( )
{
  Sheet.Def( 0, 30 );
  A( -8, -1.5, 1 );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  B( -4.5 + 1.5 * cos( Arc( Phi ) ), -8 + sin( Arc( Phi ) ), 5 + 1.5 * sin( Arc( 2 * Phi ) ) );
  const MongeView &top = Sheet.Top( ), &front = Sheet.Front( );
  const P2d a1 = top.Image( A ), b1 = top.Image( B ), a2 = front.Image( A ), b2 = front.Image( B );

  // x14 parallel to A'B', 2.5 units to its right; oriented so that the new view (on the left of
  // the oriented ground line) lies beyond it, away from the top view
  V2d d = b1 - a1;
  d.Normalize( );
  V2d side = d.Normal( );
  if ( side.x < 0 ) side = -1.0 * side;
  StrL2d x14( a1 + 2.5 * side, d );
  if ( x14.OrientedDistance( a1 ) > 0 )
    x14 = StrL2d( a1 + 2.5 * side, -1.0 * d );
  const MongeView view4 = top.Auxiliary( x14 );
  const P2d a4 = view4.Image( A ), b4 = view4.Image( B );

  Sheet.DrawGroundLines( Black, -14, 4, 0, 0 );
  const Real t0 = x14.GetParameter( a1 ), t1 = x14.GetParameter( b1 );
  x14.Draw( Black, ( t0 < t1 ? t0 : t1 ) - 4, ( t0 < t1 ? t1 : t0 ) + 4, MEDIUM );
  P2d label = x14.InBetweenPoint( ( t0 < t1 ? t1 : t0 ) + 4.3 );
  PrintString( Black, label.x, label.y, "x14" );

  // ordinates: top–front, and normal to x14 up to the new images; the carried heights in green
  StraightLine2d( LightGray, a1, a2, THIN );
  StraightLine2d( LightGray, b1, b2, THIN );
  StraightLine2d( LightGray, a1, a4, THIN );
  StraightLine2d( LightGray, b1, b4, THIN );
  StraightLine2d( Green, P2d( a2.x, 0 ), a2, MEDIUM );
  StraightLine2d( Green, P2d( b2.x, 0 ), b2, MEDIUM );
  StraightLine2d( Green, x14.NormalProjectionOfPoint( a4 ), a4, MEDIUM );
  StraightLine2d( Green, x14.NormalProjectionOfPoint( b4 ), b4, MEDIUM );

  StraightLine2d( Blue, a1, b1, THICK );
  StraightLine2d( Blue, a2, b2, THICK );
  StraightLine2d( Red, a4, b4, VERY_THICK );
  Sheet.MarkPoint( A, Blue, "A", false );
  Sheet.MarkPoint( B, Blue, "B", false );
  a4.Mark( Red, 0.15 );
  b4.Mark( Red, 0.15 );
  a4.AttachString( Red, 0.3, 0.3, "A4" );
  b4.AttachString( Red, 0.3, 0.3, "B4" );

  const Real slope = fabs( Angle( b4 - a4, x14.GetDir( ) ) );
  PrintString( Red, -14, 10, "A4B4 = %.4f   (true length |AB| = %.4f)", a4.Distance( b4 ), A.Distance( B ) );
  PrintString( Black, -14, 8.8, "A'B' = %.4f,  A''B'' = %.4f,  slope against the top plane %.2f deg", a1.Distance( b1 ),
               a2.Distance( b2 ), slope > 90 ? 180 - slope : slope );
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
    xyCoordinates( -15.0, 15.0, -12.0, 10.5 );
  }
}
