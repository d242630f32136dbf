// rabbit_and_dogs: two wild dogs hunt a rabbit; the dogs head straight for it, the rabbit flees
// from both and heads for its sheltering cave, and doubles (jumps in a random direction) when a dog
// comes close. It is caught ("HIT") or reaches the cave ("SAFE") (handbook 2.2, Example 2.18,
// Figure 2.23). Random doubling, reproducible with --seed N; the animals are pictures.
#include "opengeom.h"

P2d Rabbit, Dog1, Dog2;
const P2d Cave( 9, 5.5 );
// steps a frame: the default hunt (seed 20260101) is over near frame 160 of the scene's 200
const Real VelRabbit = 0.07, VelDog1 = 0.0875, VelDog2 = 0.0826;
const Real DoubleLimit = 1.4, HitLimit = 0.35, SafetyLimit = 0.6;
Boolean Hit, Safe;
RandNum Jump;
PathCurve2d RabbitPath, Dog1Path, Dog2Path;
TextureMap RabbitMap, DogMap;
Rect2d RabbitRect, Dog1Rect, Dog2Rect;
const Real W = 1.8, H = 1.35;

// the random jump of a doubling rabbit
Real Double( )
{
  return Jump( );
}

void PlaceOn( Rect2d &rect, const P2d &P )
{
  rect.Translate( P.x - 0.5 * W - rect[1].x, P.y - rect[1].y );
}

void Scene::Init( )
{
  Rabbit.Def( -9, -4 );
  RandNum start( -1, 1 );
  Dog1.Def( -10 + 2 * start( ), 6 + start( ) );
  Dog2.Def( 2 + 2 * start( ), -8 + start( ) );
  Jump.Def( -1.6, 1.6 );
  Hit = Safe = false;
  RabbitPath.Def( Blue, 3000 );
  Dog1Path.Def( Gray, 3000 );
  Dog2Path.Def( Gray, 3000 );
  RabbitMap.LoadFromBitmapFile( "data/rabbit.png" );
  DogMap.LoadFromBitmapFile( "data/dog.png" );
  RabbitRect.Def( NoColor, W, W );
  Dog1Rect.Def( NoColor, W, H );
  Dog2Rect.Def( NoColor, W, H );
  AllowRestart( );
}

void Scene::Draw( )
{
  Circ2d cave;
  cave.Def( Brown, Cave, SafetyLimit, FILLED );
  cave.Draw( THIN );
  Cave.AttachString( Brown, 0.8, -0.2, "cave" );
  RabbitPath.Draw( THIN );
  Dog1Path.Draw( THIN );
  Dog2Path.Draw( THIN );
  PlaceOn( RabbitRect, Rabbit );
  PlaceOn( Dog1Rect, Dog1 );
  PlaceOn( Dog2Rect, Dog2 );
  RabbitRect.ShadeWithTexture( RabbitMap );
  Dog1Rect.ShadeWithTexture( DogMap );
  Dog2Rect.ShadeWithTexture( DogMap );
  if ( Hit )
  {
    Rabbit.AttachString( Red, -0.4, W + 0.3, "HIT" );  // above the pictures, which stand on the animals
    if ( FrameNum( ) % 20 < 10 )
      Rabbit.Mark( Red, 0.4 );
  }
  else if ( Safe )
  {
    Rabbit.AttachString( DarkGreen, -0.5, W + 0.3, "SAFE" );
    Rabbit.Mark( Green, 0.3 );
  }
  else
    Rabbit.Mark( Blue, 0.2, 0.1 );
  Dog1.Mark( Black, 0.2, 0.1 );
  Dog2.Mark( Black, 0.2, 0.1 );
}

void Scene::Animate( )
{
  if ( !Hit && !Safe )
  {
    RabbitPath.AddPoint( Rabbit );
    Dog1Path.AddPoint( Dog1 );
    Dog2Path.AddPoint( Dog2 );
    V2d dog1_dir = Rabbit - Dog1;
    V2d dog2_dir = Rabbit - Dog2;
    V2d rabbit_dir = Cave - Rabbit;
    dog1_dir.Normalize( );
    dog2_dir.Normalize( );
    rabbit_dir.Normalize( );
    // away from both dogs and towards the cave
    rabbit_dir = dog1_dir + dog2_dir + 2 * rabbit_dir;
    if ( rabbit_dir.Length( ) > 1e-9 )
      rabbit_dir.Normalize( );
    rabbit_dir *= VelRabbit;
    Rabbit.Translate( rabbit_dir );
    dog1_dir *= VelDog1;
    Dog1.Translate( dog1_dir );
    dog2_dir *= VelDog2;
    Dog2.Translate( dog2_dir );

    // (the handbook does these tests at the end of Draw; here they belong to the step)
    if ( Dog1.Distance( Rabbit ) < DoubleLimit || Dog2.Distance( Rabbit ) < DoubleLimit )
    {
      V2d v( Double( ), Double( ) );
      Rabbit.Translate( v );
    }
    if ( Dog1.Distance( Rabbit ) < HitLimit || Dog2.Distance( Rabbit ) < HitLimit )
      Hit = true;
    if ( Rabbit.Distance( Cave ) < SafetyLimit )
      Safe = true;
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -10.0, 9.0 );
  }
}
