// cats_and_dog1: a dog chases two cats at once. The cats run on circles; the dog always runs
// towards both, i.e. towards their midpoint, and sooner or later follows a curve close to the
// trochoid that midpoint describes (handbook 2.2, Example 2.18, Figure 2.21). Start positions and
// speeds are random: og render cats_and_dog1 --seed N shows another chase for each N. The dog and
// the cats are pictures (examples/data/dog.png, cat.png) on rectangles that move with them.
#include "opengeom.h"

P2d Dog, Cat1, Cat2, M1, M2;
Real VelCat1, VelCat2, VelDog;  // degrees a frame about M1, M2; the dog's step
PathCurve2d DogPath, Cat1Path, Cat2Path;
TextureMap DogMap, CatMap;
Circ2d Run1, Run2;  // the circles the cats run on
Real Xmin, Xmax, Ymin, Ymax;  // the window: the cats' circles and the dog's start, with room
Rect2d DogRect, Cat1Rect, Cat2Rect;
const Real DogW = 2.6, DogH = 1.95, CatW = 1.8, CatH = 1.8;

void Scene::Init( )
{
  RandNum rnd;
  rnd.Def( -6, 6 );
  M1.Def( rnd( ), 0.6 * rnd( ) );
  M2.Def( rnd( ), 0.6 * rnd( ) );
  RandNum rad( 1.5, 4.5 ), phi( 0, 360 ), vel( 0.8, 1.6 ), sign( -1, 1 );
  Cat1 = M1 + rad( ) * V2d( 1, 0 ).Rotate( phi( ) );
  Cat2 = M2 + rad( ) * V2d( 1, 0 ).Rotate( phi( ) );
  // the characteristic VelCat1 : VelCat2 of the trochoid: random, but never near 1 : 1, where
  // the midpoint of the cats would only turn on a circle
  RandNum pick( 0, 6 );
  const Real ratio[6] = { 2, 3, -2, -3, 1.5, -1.5 };
  VelCat1 = vel( ) * ( sign( ) < 0 ? -1 : 1 );
  VelCat2 = VelCat1 * ratio[ (int) pick( ) ];
  RandNum dog_pos( -10, 10 ), dog_vel( 0.06, 0.2 );
  Dog.Def( dog_pos( ), 0.8 * dog_pos( ) );
  VelDog = dog_vel( );

  DogPath.Def( Red, 4000 );
  Cat1Path.Def( LightBlue, 2000 );
  Cat2Path.Def( LightGreen, 2000 );
  DogMap.LoadFromBitmapFile( "data/dog.png" );
  CatMap.LoadFromBitmapFile( "data/cat.png" );
  // the rectangles' first vertex follows its animal; the pictures stand above it
  DogRect.Def( NoColor, DogW, DogH );
  DogRect.Translate( Dog.x - 0.5 * DogW, Dog.y );
  Cat1Rect.Def( NoColor, CatW, CatH );
  Cat1Rect.Translate( Cat1.x - 0.5 * CatW, Cat1.y );
  Cat2Rect.Def( NoColor, CatW, CatH );
  Cat2Rect.Translate( Cat2.x - 0.5 * CatW, Cat2.y );
  // the window holds this chase, not every possible one: the cats' circles, the dog's start
  // (the dog only comes closer), room for the pictures above the points and for the caption
  const Real r1 = Cat1.Distance( M1 ), r2 = Cat2.Distance( M2 );
  Run1.Def( LightBlue, M1, r1 );
  Run2.Def( LightGreen, M2, r2 );
  Xmin = fmin( fmin( M1.x - r1, M2.x - r2 ), Dog.x ) - 1.5;
  Xmax = fmax( fmax( M1.x + r1, M2.x + r2 ), Dog.x ) + 1.5;
  Ymin = fmin( fmin( M1.y - r1, M2.y - r2 ), Dog.y ) - 0.8;
  Ymax = fmax( fmax( M1.y + r1, M2.y + r2 ), Dog.y ) + 3.2;
  AllowRestart( );
}

void Scene::Draw( )
{
  Run1.Draw( THIN );
  Run2.Draw( THIN );
  Cat1Path.Draw( THIN );
  Cat2Path.Draw( THIN );
  DogPath.Draw( MEDIUM );
  M1.Mark( Blue, 0.12, 0.06 );
  M2.Mark( Green, 0.12, 0.06 );
  Cat1.Mark( Blue, 0.15 );
  Cat2.Mark( Green, 0.15 );
  Dog.Mark( Red, 0.15 );
  Cat1Rect.ShadeWithTexture( CatMap );
  Cat2Rect.ShadeWithTexture( CatMap );
  DogRect.ShadeWithTexture( DogMap );
  PrintString( Black, Xmin + 0.3, Ymax - 0.6, "the dog runs towards both cats (seed %llu)", (unsigned long long) RandomSeed( ) );
}

void Scene::Animate( )
{
  DogPath.AddPoint( Dog );
  Cat1Path.AddPoint( Cat1 );
  Cat2Path.AddPoint( Cat2 );
  // towards both cats: the direction D→C1 + D→C2 = OC1 + OC2 − 2 OD, i.e. towards their midpoint
  V2d dog_dir = Cat1 - Dog;
  dog_dir += Cat2 - Dog;
  // At most a step of VelDog; a dog that is closer than that to the midpoint stops on it (the
  // listing's unshortened step 2·DM would make it jump across the midpoint).
  if ( 0.5 * dog_dir.Length( ) > VelDog )
  {
    dog_dir.Normalize( );
    dog_dir *= VelDog;
  }
  else
    dog_dir *= 0.5;
  Dog.Translate( dog_dir );
  DogRect.Translate( dog_dir );

  Cat1.Rotate( M1, VelCat1 );
  Cat1Rect.Translate( Cat1.x - 0.5 * CatW - Cat1Rect[1].x, Cat1.y - Cat1Rect[1].y );
  Cat2.Rotate( M2, VelCat2 );
  Cat2Rect.Translate( Cat2.x - 0.5 * CatW - Cat2Rect[1].x, Cat2.y - Cat2Rect[1].y );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( Xmin, Xmax, Ymin, Ymax );
  }
}
