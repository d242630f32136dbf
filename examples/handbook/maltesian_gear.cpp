// maltesian_gear: a mechanism with periods of standstill — a crank turning with constant speed
// drives a Maltese cross through 90° in one quarter of its turn; in the other three quarters the
// cross stands still, locked by the crank disk (handbook 2.3, Example 2.23, Figures 2.29, 2.30).
// The kinematics are in MalteseGear; the shapes are drawn as in the handbook: a red square
// covered by white slots and corner discs, and the crank as a complex polygon.
#include "opengeom.h"

MalteseGear Gear;
const Real A = 4;         // half the side of the cross
const Real Delta = 1;     // degrees of the crank a frame
Rect2d MaltRect1, MaltRect2[4];
Circ2d InvMalt1[4], InvMalt3[4];
ComplexPoly2d Crank1;     // the locking disk with its notch, in the crank's start position
Real CrankStart;          // the crank angle of that position

void Scene::Init( )
{
  Gear.Def( A, 0.35 );
  const Real r1 = Gear.R1( ), r2 = Gear.R2( ), r3 = Gear.PinRadius( );
  int i;

  // the cross: a red square, four white slots ending in half discs, four white corner discs
  MaltRect1.Def( Red, 2 * A, 2 * A, FILLED );
  MaltRect1.Translate( -A, -A );
  for ( i = 0; i < 4; i++ )
  {
    MaltRect2[i].Def( PureWhite, A - r2 + 0.1, 2 * r3, FILLED );
    MaltRect2[i].Translate( r2, -r3 );
    MaltRect2[i].Rotate( Origin2d, 90 * i );
    InvMalt3[i].Def( PureWhite, P2d( r2, 0 ), r3, FILLED );
    InvMalt3[i].Rotate( Origin2d, 90 * i );
    InvMalt1[i].Def( PureWhite, P2d( A, A ), r1, FILLED );
    InvMalt1[i].Rotate( Origin2d, 90 * i );
  }

  // the crank disk: the circle of radius r1 about the crank centre C without the notch cut by the
  // circle about the cross's centre of radius √(A² + b²) — drawn for the pin pointing at O
  const P2d C = Gear.CrankCenter( );
  const Real rad = Gear.CutRadius( );
  Circ2d disk, cut;
  disk.Def( NoColor, C, r1 );
  cut.Def( NoColor, Origin2d, rad );
  P2d S1, S2;
  disk.SectionWithCircle( cut, S1, S2 );
  if ( S1.x > S2.x )
  {
    P2d T = S1;
    S1 = S2;
    S2 = T;
  }
  const int m1 = 20, m2 = 60;
  Poly2d p[1];
  p[0].Def( NoColor, m1 + m2, FILLED );
  // the notch: from S1 to S2 along the cut circle (concave), then back along the disk's far side
  Real phi1 = atan2( S1.y, S1.x ), phi2 = atan2( S2.y, S2.x );
  for ( i = 1; i <= m1; i++ )
  {
    Real phi = phi1 + ( phi2 - phi1 ) * ( i - 1 ) / ( m1 - 1 );
    p[0][i]( rad * cos( phi ), rad * sin( phi ) );
  }
  Real psi1 = atan2( S2.y - C.y, S2.x - C.x ), psi2 = atan2( S1.y - C.y, S1.x - C.x );
  if ( psi2 < psi1 )
    psi2 += 2 * PI;
  for ( i = 1; i <= m2; i++ )
  {
    Real psi = psi1 + ( psi2 - psi1 ) * i / ( m2 + 1 );
    p[0][m1 + i]( C.x + r1 * cos( psi ), C.y + r1 * sin( psi ) );
  }
  Crank1.Def( Blue, 1, p );
  CrankStart = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  int i;
  // the parts are defined for cross angle 0: slots along the axes, one pointing at the crank centre
  const Real psi = Gear.CrossAngle( );
  Rect2d r = MaltRect1;
  r.Rotate( Origin2d, psi );
  r.Shade( );
  for ( i = 0; i < 4; i++ )
  {
    r = MaltRect2[i];
    r.Rotate( Origin2d, psi );
    r.Shade( );
  }
  for ( i = 0; i < 4; i++ )
  {
    Circ2d c = InvMalt1[i];
    c.Rotate( Origin2d, psi );
    c.Shade( );
    c = InvMalt3[i];
    c.Rotate( Origin2d, psi );
    c.Shade( );
  }

  // the crank: disk, bar and pin, turned about C
  const P2d C = Gear.CrankCenter( ), Pin = Gear.PinCenter( );
  ComplexPoly2d crank = Crank1;
  crank.Rotate( C, Gear.CrankAngle( ) - CrankStart );
  crank.Shade( );
  StraightLine2d( DarkBlue, C, Pin, 12 );
  Circ2d pin;
  pin.Def( DarkBlue, Pin, Gear.PinRadius( ), FILLED );
  pin.Draw( THIN );
  C.Mark( Black, 0.2, 0.1 );
  Origin2d.Mark( Black, 0.2, 0.1 );

  PrintString( Black, -11.5, 10, "crank %6.1f°   cross %6.1f°   %s", Gear.CrankAngle( ), Gear.CrossAngle( ),
               Gear.IsDriving( ) ? "driving" : "standstill" );
}

void Scene::Animate( )
{
  Gear.Rotate( Delta );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -6.5, 10.8 );
  }
}
