// cats_and_dog2: the attractor of the dog chasing two cats, and how it is generated. The dog runs
// towards the midpoint M of the cats C1, C2; M runs on a trochoid: translate the rod M2C2 to the
// midpoint O of M1M2 and the rod M1C1 to its end — the midpoint of O and the far end is M. The
// dog's path is drawn with a delay, so that one sees it settle on the trochoid (handbook 2.2,
// Example 2.18, Figure 2.22). Random start, reproducible with --seed N.
#include "opengeom.h"

P2d Dog, Cat1, Cat2, M1, M2, O;
Real VelCat1, VelCat2, VelDog;
PathCurve2d DogPath, MPath;
TextureMap DogMap, CatMap;
Circ2d Run1, Run2;  // the circles the cats run on
Real Xmin, Xmax, Ymin, Ymax;  // the window: the cats' circles and the dog's start, with room
Rect2d DogRect, Cat1Rect, Cat2Rect;
const Real DogW = 2.6, DogH = 1.95, CatW = 1.8, CatH = 1.8;
const int Delay = 150;  // frames before the dog's path is drawn

void Scene::Init( )
{
  RandNum rnd;
  rnd.Def( -5, 5 );
  M1.Def( rnd( ), 0.6 * rnd( ) );
  M2.Def( rnd( ), 0.6 * rnd( ) );
  O = 0.5 * ( M1 + M2 );
  RandNum rad( 1.5, 4.5 ), phi( 0, 360 ), vel( 0.8, 1.6 ), sign( -1, 1 );
  Cat1 = M1 + rad( ) * V2d( 1, 0 ).Rotate( phi( ) );
  Cat2 = M2 + rad( ) * V2d( 1, 0 ).Rotate( phi( ) );
  // the characteristic VelCat1 : VelCat2 of the trochoid: random, but never near 1 : 1, where
  // the midpoint of the cats would only turn on a circle
  RandNum pick( 0, 6 );
  const Real ratio[6] = { 2, 3, -2, -3, 1.5, -1.5 };
  VelCat1 = vel( ) * ( sign( ) < 0 ? -1 : 1 );
  VelCat2 = VelCat1 * ratio[ (int) pick( ) ];
  // a dog faster than M can ever be, so that it catches up with the attractor
  Real vel_m = 0.5 * ( Cat1.Distance( M1 ) * Arc( fabs( VelCat1 ) ) + Cat2.Distance( M2 ) * Arc( fabs( VelCat2 ) ) );
  VelDog = fmax( 1.2 * vel_m, vel_m + 0.08 );
  RandNum dog_pos( -10, 10 );
  Dog.Def( dog_pos( ), 0.8 * dog_pos( ) );

  DogPath.Def( Red, 4000 );
  MPath.Def( Magenta, 4000 );
  DogMap.LoadFromBitmapFile( "data/dog.png" );
  CatMap.LoadFromBitmapFile( "data/cat.png" );
  DogRect.Def( NoColor, DogW, DogH );
  Cat1Rect.Def( NoColor, CatW, CatH );
  Cat2Rect.Def( NoColor, CatW, CatH );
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

// a rectangle's first vertex moved to stand centred on P
void PlaceOn( Rect2d &rect, const P2d &P, Real w )
{
  rect.Translate( P.x - 0.5 * w - rect[1].x, P.y - rect[1].y );
}

void Scene::Draw( )
{
  Run1.Draw( THIN );
  Run2.Draw( THIN );
  const P2d M = 0.5 * ( Cat1 + Cat2 );
  const P2d C2s = O + ( Cat2 - M2 );   // the rod M2C2 translated to O
  const P2d C1s = C2s + ( Cat1 - M1 ); // the rod M1C1 translated to its end
  // the dog's path under the trochoid of M, the attractor it settles on
  if ( FrameNum( ) > Delay )
    DogPath.Draw( THICK );
  MPath.Draw( MEDIUM );
  StraightLine2d( LightBlue, M1, Cat1, THIN );
  StraightLine2d( LightGreen, M2, Cat2, THIN );
  StraightLine2d( Gray, Cat1, Cat2, THIN );
  StraightLine2d( DarkGreen, O, C2s, MEDIUM );
  StraightLine2d( DarkBlue, C2s, C1s, MEDIUM );
  StraightLine2d( Gray, O, C1s, THIN );
  O.Mark( Black, 0.15, 0.08 );
  M1.Mark( Blue, 0.12, 0.06 );
  M2.Mark( Green, 0.12, 0.06 );
  M.Mark( Magenta, 0.14 );
  Cat1.Mark( Blue, 0.15 );
  Cat2.Mark( Green, 0.15 );
  Dog.Mark( Red, 0.15 );
  PlaceOn( Cat1Rect, Cat1, CatW );
  PlaceOn( Cat2Rect, Cat2, CatW );
  PlaceOn( DogRect, Dog, DogW );
  Cat1Rect.ShadeWithTexture( CatMap );
  Cat2Rect.ShadeWithTexture( CatMap );
  DogRect.ShadeWithTexture( DogMap );
  PrintString( Black, Xmin + 0.3, Ymax - 0.6, "M, the cats' midpoint, runs on a trochoid; the dog follows it" );
}

void Scene::Animate( )
{
  MPath.AddPoint( 0.5 * ( Cat1 + Cat2 ) );
  if ( FrameNum( ) >= Delay )
    DogPath.AddPoint( Dog );
  // the cats run first, then the dog heads for their new midpoint
  Cat1.Rotate( M1, VelCat1 );
  Cat2.Rotate( M2, VelCat2 );
  const P2d M = 0.5 * ( Cat1 + Cat2 );
  V2d dog_dir = M - Dog;
  if ( dog_dir.Length( ) > VelDog )
  {
    dog_dir.Normalize( );
    dog_dir *= VelDog;
  }
  Dog.Translate( dog_dir );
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
