// comets_fate: a comet enters a system of planets that orbit a sun. The gravity of the sun and of
// each planet pulls it by g / r² a frame on top of its own constant velocity; it leaves the system
// or crashes into a planet or the sun (a blinking red point). The planets' masses, orbits and
// speeds are random: og render comets_fate --seed N (handbook 2.2, Example 2.19, Figure 2.24).
#include "opengeom.h"

const int N = 4;                // planets
P2d Sun, Planet[N], Comet;
Real Grav[N], GravSun, Omega[N];
V2d CVel;                       // the comet's own velocity
Boolean Hit;
PathCurve2d CometPath;
Circ2d Orbit[N];

void Scene::Init( )
{
  Sun.Def( 0, 0 );
  GravSun = 0.25;
  RandNum rad( 2.5, 8.5 ), angle( 0, 360 ), omega( 0.3, 1.2 ), grav( 0.01, 0.06 );
  for ( int i = 0; i < N; i++ )
  {
    Planet[i].Def( rad( ), 0 );
    Planet[i].Rotate( Sun, angle( ) );
    Omega[i] = omega( );
    Grav[i] = grav( );
    Orbit[i].Def( LightGray, Sun, Planet[i].Distance( Sun ) );
  }
  RandNum start( -6, 6 ), speed( 0.06, 0.12 );
  Comet.Def( 14, start( ) );
  CVel.Def( -speed( ), 0 );  // parallel to the x-axis, towards the sun
  Hit = false;
  CometPath.Def( Red, 5000 );
  AllowRestart( );
}

void Scene::Draw( )
{
  for ( int i = 0; i < N; i++ )
    Orbit[i].Draw( THIN );
  CometPath.Draw( MEDIUM );
  // each body drawn with the radius within which the comet crashes into it: g / r² ≥ r
  Sun.Mark( Orange, cbrt( GravSun ) );
  for ( int i = 0; i < N; i++ )
    Planet[i].Mark( Blue, cbrt( Grav[i] ) );
  // a crashed comet blinks
  if ( !Hit || FrameNum( ) % 20 < 10 )
    Comet.Mark( Hit ? Red : Black, Hit ? 0.4 : 0.15 );
  if ( Hit )
    PrintString( Red, -13, 8.5, "the comet crashed" );
}

void Scene::Animate( )
{
  int i;
  if ( Hit )
    return;
  CometPath.AddPoint( Comet );

  // Compute the distances of the comet to the sun and the planets.
  Real Rad, R[N];
  Rad = Comet.Distance( Sun );
  for ( i = 0; i < N; i++ )
    R[i] = Comet.Distance( Planet[i] );

  // It moves under the gravity of all of them, reciprocal to the squared distance.
  V2d v = Sun - Comet;
  v.Normalize( );
  Comet += GravSun / Rad / Rad * v;
  for ( i = 0; i < N; i++ )
  {
    v = Planet[i] - Comet;
    v.Normalize( );
    Comet += Grav[i] / R[i] / R[i] * v;
  }
  Comet += CVel;

  // Rotate the planets.
  for ( i = 0; i < N; i++ )
    Planet[i].Rotate( Sun, Omega[i] );

  // Too close to the sun or a planet (within the radius g/r² ≥ r, i.e. g ≥ r³, a step would throw
  // it through the body): lost in its atmosphere. Tested where the next frame shows them, so a
  // comet that is drawn free is outside every body.
  if ( GravSun > pow( Comet.Distance( Sun ), 3 ) )
  {
    Comet = Sun;
    Hit = true;
  }
  for ( i = 0; i < N && !Hit; i++ )
    if ( Grav[i] > pow( Comet.Distance( Planet[i] ), 3 ) )
    {
      Comet = Planet[i];
      Hit = true;
    }
  if ( Hit )
    CometPath.AddPoint( Comet );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -15.0, 15.0, -10.0, 10.0 );
  }
}
