// cast_shadows: solids on a floor cast their shadows — for the first half of the animation in the
// sun (a parallel light turning about the vertical), then under a lamp (a central light circling
// above them, marked by a small orange star). The renderers draw the shadows on the floor and on the
// other solids (a shadow map in the window and the PNG, exact polygons in SVG, PDF and EPS). On top, two constructions of descriptive geometry: the light ray through the top
// corner of the cube to its shadow on the floor, and the outline of the ball's shadow — an exact
// conic, an ellipse in the sun (handbook 5.1, descriptive geometry: shadows).
#include "opengeom.h"

Poly3d Floor;
Box Cube;
RegPrism Column;
RegFrustum Cone;
Sphere Ball;
Solid Block;  // a solid of src/solids: a cube rounded by a sphere (their intersection)
const P3d CubeCorner( -3, -1, 4 );
const P3d BallCenter( 2.5, 3, 3.2 );
const Real BallRadius = 1.5;
const int Half = 180;  // frames in the sun, then as many under the lamp
Real Phi;
bool Lamp;

// The light of frame `frame`: the sun turning about the vertical, or the lamp circling above.
// (A frame takes the light that Init or the Animate before it set.)
void SetLight( int frame )
{
  Lamp = frame > Half;
  if ( Lamp )
    PointLight( 7 * cos( Arc( Phi ) ), 7 * sin( Arc( Phi ) ), 13 );
  else
    ParallelLight( cos( Arc( Phi ) ), sin( Arc( Phi ) ), 1.4 );
}

void Scene::Init( )
{
  Floor.Def( Gray, { P3d( -13, -10, 0 ), P3d( 13, -10, 0 ), P3d( 13, 10, 0 ), P3d( -13, 10, 0 ) } );
  Cube.Def( Red, P3d( -7, -5, 0 ), CubeCorner );
  Column.Def( Green, 1.2, 6, 48 );
  Column.Translate( 6, -3, 0 );
  Cone.Def( Orange, 2, 0.01, 4, 48 );
  Cone.Translate( -6, 5, 0 );
  Ball.Def( Blue, BallCenter, BallRadius, 40 );
  Box box;
  box.Def( Yellow, P3d( 3, -9, 0 ), P3d( 7, -5, 4 ) );
  Sphere round;
  round.Def( Yellow, P3d( 5, -7, 2 ), 2.6, 40 );
  Solid rounding;
  rounding.Def( Yellow, round );
  Block.Def( Yellow, box );
  Block = Block * rounding;
  Phi = 200;
  CastShadows( );
  SetLight( 1 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Floor.Shade( );  // larger than the picture: the solids and their shadows are what it is about
  Essential( true );
  Cube.Shade( );
  Column.Shade( );
  Cone.Shade( );
  Ball.Shade( SMOOTH, REFLECTING );
  Block.Shade( );

  // The constructions: a shadow is where the light ray meets the receiving plane.
  const ShadowLight light = Lamp ? ShadowLight::Central( LightPoint( ) ) : ShadowLight::Parallel( LightDirection( ) );
  const Shadow shadow( light, Plane( Origin, V3d( 0, 0, 1 ) ) );
  const P3d corner_shadow = shadow.OfPoint( CubeCorner );
  StraightLine3d( Black, CubeCorner, corner_shadow, THIN, 0.02 );
  corner_shadow.Mark( Black, 0.15 );
  CubeCorner.Mark( Black, 0.15 );
  Conic3d ball_shadow = shadow.OfSphere( BallCenter, BallRadius, Black );
  ball_shadow.Draw( MEDIUM );
  Essential( false );
  if ( light.central )  // the lamp as a small star of lines: lines cast no shadows, a ball around it would
  {
    const V3d arms[ 3 ] = { V3d( 0.5, 0, 0 ), V3d( 0, 0.5, 0 ), V3d( 0, 0, 0.5 ) };
    for ( const V3d& arm : arms )
      StraightLine3d( Orange, light.position - arm, light.position + arm, THICK );
  }
}

void Scene::Animate( )
{
  Phi += 2;
  SetLight( FrameNum( ) + 1 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 24, -32, 22 );
    ChangeTarget( 0, 0, 1 );
  }
}
