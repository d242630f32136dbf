// perspective_collineation: the perspective collineation (central collineation) with centre Z,
// axis a and one pair P → P1: every point moves along its line through Z, the points of the axis
// stay, and a line and its image meet on the axis. A house and a circle are mapped; as P1 moves,
// the vanishing line v (mapped to infinity) sweeps over the circle and its image changes from an
// ellipse to a parabola and a hyperbola (handbook 5.2, projective geometry).
#include "opengeom.h"

P2d Z, P;
StrL2d Axis;
Real Phi;
const int NH = 7;
P2d House[ NH ];
Conic Circle;

void Scene::Init( )
{
  Z( 0, 9 );
  P( -2, 2 );
  Axis.Def( P2d( -10, -6 ), V2d( 1, 0.05 ) );
  House[ 0 ]( -9, -4 ); House[ 1 ]( -5, -4 ); House[ 2 ]( -5, -1 ); House[ 3 ]( -7, 1 );
  House[ 4 ]( -9, -1 ); House[ 5 ]( -9, -4 ); House[ 6 ]( -5, -1 );
  const Real d[6] = { 1, 0, 1, -12, -8, 36 + 16 - 12.25 };  // (x − 6)² + (y − 4)² = 3.5²
  Circle.Def( Blue, 200, d );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // P1 slides along the ray ZP beyond the axis: the vanishing line (parallel to the axis) moves
  // over the circle
  const Real lambda = 2.8 + 0.6 * sin( Arc( Phi ) );
  P2d P1 = Z + lambda * ( P - Z );
  Collineation2d H;
  H.DefPerspective( Z, Axis, P, P1 );

  Axis.Draw( Black, -9, 29, THICK );
  PrintString( Black, 19.5, -4.7, "axis a" );
  std::optional<StrL2d> v = H.VanishingLine( );
  if ( v )
  {
    v->Draw( LightGray, -40, 40, MEDIUM );
    P2d label = v->NormalProjectionOfPoint( P2d( 13, 0 ) );
    PrintString( Gray, label.x, label.y + 0.3, "vanishing line" );
  }

  // the house and its image, with the rays through corresponding vertices
  L2d house;
  house.Def( Blue, NH, House );
  house.Draw( MEDIUM );
  L2d image = H.Map( house );
  image.Draw( Red, MEDIUM );
  for ( int i = 0; i < 5; i++ )
  {
    std::optional<P2d> Q = H.TryMap( House[ i ] );
    if ( Q ) StraightLine2d( LightGray, Z, Z.Distance( *Q ) > Z.Distance( House[ i ] ) ? *Q : House[ i ], THIN );
  }
  // a side and its image meet on the axis
  StrL2d side( House[ 3 ], House[ 2 ] ), side1 = H.Map( side );
  if ( std::optional<P2d> S = side.Intersection( side1 ) )
  {
    StraightLine2d( Blue, House[ 2 ], *S, THIN );
    std::optional<P2d> Q = H.TryMap( House[ 2 ] );
    if ( Q ) StraightLine2d( Red, *Q, *S, THIN );
    S->Mark( Black, 0.2, 0.1 );
  }

  // the circle and its image conic
  Circle.Draw( MEDIUM );
  Conic image_circle = H.Map( Circle, Red, 300 );
  image_circle.Draw( THICK );
  PrintString( Red, -19, 9, "image of the circle: %s", image_circle.TypeName( ) );

  Z.Mark( Black, 0.3, 0.15 );
  Z.AttachString( Black, 0.4, 0.4, "Z" );
  StraightLine2d( Green, Z, P1, THIN );
  P.Mark( Blue, 0.25, 0.12 );
  P1.Mark( Red, 0.25, 0.12 );
  P.AttachString( Blue, -1.0, 0.3, "P" );
  P1.AttachString( Red, 0.4, -0.3, "P1" );
  PrintString( Black, -19, 10.5, "perspective collineation: centre Z, axis a, P -> P1" );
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
    xyCoordinates( -20.0, 20.0, -12.0, 12.0 );
  }
}
