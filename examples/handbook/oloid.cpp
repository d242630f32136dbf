// oloid: the convex hull of two equal circles in perpendicular planes, each through the other's
// centre — a developable surface. First a tripod (generator, tangent line across it, normal) is
// moved along the surface: it stays tangent along whole generators. Then the oloid rolls on a
// fixed plane without slipping, touching it along one generator at a time (marked red): the
// "wobbler" of the handbook preface, Figure 1.3.
#include "opengeom.h"

const Real R = 3;
const int StageFrames = 240;
Oloid Wobbler, Rolling;
Circ3d K1, K2;
PathCurve3d Track1, Track2;
Poly3d Ground;
Real U, Contact;

V3d OutwardNormal( Oloid &o, Real u, Real v )
{
  V3d n = o.Normal( u, v );
  P3d centre = o.Place( P3d( R / 2, 0, 0 ) );
  if ( n * ( o.Point( u, v ) - centre ) < 0 )
    n = -1.0 * n;
  return n;
}

// Turns the rolling oloid about the line where its tangent plane along generator u meets the
// ground, until that plane is the ground: the next step of rolling without slipping.
void RollTo( Real u )
{
  P3d p = Rolling.Point( u, 0.5 );
  V3d n = OutwardNormal( Rolling, u, 0.5 );
  V3d down( 0, 0, -1 );
  V3d axis = n ^ down;
  Real angle = Deg( atan2( axis.Length( ), n * down ) );
  if ( axis.Length( ) < 1e-12 )
    return;
  std::optional<StrL3d> line = Plane( p, n ).SectionWithPlane( Plane( Origin, Zdir ) );
  P3d on = line ? line->GetPoint( ) : p;
  Rolling.Rotate( StrL3d( on, axis ), angle );
}

void StartRolling( )
{
  Rolling.Def( Yellow, R, 160, 8 );
  Contact = 0.5;
  // put generator 0.5 on the ground, the oloid above it
  P3d p = Rolling.Point( Contact, 0.5 );
  V3d n = OutwardNormal( Rolling, Contact, 0.5 );
  V3d axis = n ^ V3d( 0, 0, -1 );
  Rolling.Rotate( StrL3d( p, axis ), Deg( atan2( axis.Length( ), -n.z ) ) );
  P3d q = Rolling.Point( Contact, 0.5 );
  Rolling.Translate( -q.x - 3, -q.y, -q.z );
  Track1.Def( Blue, 2000 );
  Track2.Def( Green, 2000 );
}

void DrawTripod( Real u )
{
  P3d p = Wobbler.Point( u, 0.5 );
  V3d g = Wobbler.Point( u, 1 ) - Wobbler.Point( u, 0 );
  g.Normalize( );
  V3d n = OutwardNormal( Wobbler, u, 0.5 );
  V3d across = n ^ g;
  const Real len = 2.2;
  StraightLine3d( Red, p, p + len * g, VERY_THICK, 0.05 );
  StraightLine3d( Green, p, p + len * across, VERY_THICK, 0.05 );
  StraightLine3d( Blue, p, p + len * n, VERY_THICK, 0.05 );
  ( p + len * g ).Mark( Red, 0.15 );
  ( p + len * across ).Mark( Green, 0.15 );
  ( p + len * n ).Mark( Blue, 0.15 );
  p.Mark( Black, 0.15 );
}

void Scene::Init( )
{
  Wobbler.Def( Yellow, R, 160, 8 );
  K1.Def( Black, Wobbler.Center1( ) + V3d( R, 0, 0 ), StrL3d( Wobbler.Center1( ), Zdir ), 120 );
  K2.Def( Black, Wobbler.Center2( ) + V3d( R, 0, 0 ), StrL3d( Wobbler.Center2( ), Ydir ), 120 );
  Ground.Def( LightGray, std::vector<P3d>{ P3d( -12, -8, -0.01 ), P3d( 12, -8, -0.01 ), P3d( 12, 8, -0.01 ),
                                            P3d( -12, 8, -0.01 ) } );
  U = 0;
  StartRolling( );
  AllowRestart( );
}

void Scene::Draw( )
{
  if ( FrameNum( ) <= StageFrames )
  {
    Wobbler.Shade( SMOOTH, REFLECTING );
    Wobbler.Contour( Black, MEDIUM );
    for ( int i = 0; i < 32; i++ )
      Wobbler.ULine( DarkGray, 2 * PI * i / 32, THIN );
    K1.Draw( THIN );
    K2.Draw( THIN );
    Wobbler.ULine( Red, U, THICK );
    DrawTripod( U );
  }
  else
  {
    Ground.Shade( );
    Rolling.Shade( SMOOTH, REFLECTING );
    Rolling.Contour( Black, MEDIUM );
    for ( int i = 0; i < 32; i++ )
      Rolling.ULine( DarkGray, 2 * PI * i / 32, THIN );
    StraightLine3d( Red, Rolling.Point( Contact, 0 ), Rolling.Point( Contact, 1 ), VERY_THICK, 0.02 );
    Track1.Draw( MEDIUM );
    Track2.Draw( MEDIUM );
    Rolling.Place( Wobbler.Center1( ) ).Mark( Blue, 0.2 );
    Rolling.Place( Wobbler.Center2( ) ).Mark( Green, 0.2 );
  }
}

void Scene::Animate( )
{
  if ( FrameNum( ) < StageFrames )
  {
    U = fmod( U + 2 * PI / StageFrames, 2 * PI );
    return;
  }
  // rolling: the contact generator moves on, in small steps
  for ( int k = 0; k < 8; k++ )
  {
    Contact = fmod( Contact + 2 * PI / StageFrames / 8, 2 * PI );
    RollTo( Contact );
  }
  Track1.AddPoint( Rolling.Place( Wobbler.Center1( ) ) );
  Track2.AddPoint( Rolling.Place( Wobbler.Center2( ) ) );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 10, -17, 9 );
    ChangeTarget( 1.5, 0, 0.5 );
    ParallelLight( 1, -2, 3 );
  }
}
