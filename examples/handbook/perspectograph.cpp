// perspectograph: a mechanical device for perspective figures. A point M runs along a figure F
// (an astroid); the lines l1 = MO1, l2 = MO2 to two fixed points meet the guiding line s (parallel
// to O1O2) in P1, P2. Two rods hinged at P1, P2 slide through sleeves at Q1, Q2 on the other side
// of s (Q1Q2 also parallel to s) and cross at N: N runs on a figure F' perspective to F, with s as
// the axis of the perspectivity (handbook 2.3, Example 2.21, Figure 2.27). The handbook does not
// print its linkage (rods of length Dist, two rhombi); the crossed rods here realise the same
// correspondence. Rods longer than RodLength would be needed where P1P2 > 2·Length: there the
// mechanism gives a warning and is not drawn, as in the handbook.
#include "opengeom.h"

const P2d O1( 9, 3 );
const P2d O2( O1.x, -7 );
const Real Dist = 3.5;
const Real Length = 0.9 * Dist;  // P1P2 may not exceed 8·Length
const StrL2d S( Origin2d, V2d( O2, O1 ) );
PathCurve2d PathM, PathN;
Real T, Delta;
Boolean Invalid;

// the figure F: an astroid
P2d PathPoint( Real t )
{
  Real r = 5;
  return P2d( -r * pow( cos( t ), 3 ) - 6, r * pow( sin( t ), 3 ) - 3.2 );
}

const P2d Q1( 4.5, 4 ), Q2( Q1.x, -5 );  // the sleeves
const Real RodLength = 16;

void ComputeAndMark( P2d M, Boolean add_point )
{
  StrL2d l1( M, O1 ), l2( M, O2 );
  P2d P1 = l1 * S, P2 = l2 * S;
  Invalid = P1.Distance( P2 ) > 2 * Length * 4;
  StrL2d r1( P1, Q1 ), r2( P2, Q2 );
  if ( !Invalid && r1.IsParallel( r2 ) )
    Invalid = true;
  if ( Invalid )
    return;
  P2d N = r1 * r2;
  if ( P1.Distance( N ) > RodLength || P2.Distance( N ) > RodLength )
  {
    Invalid = true;
    return;
  }
  if ( add_point )
  {
    PathM.AddPoint( M );
    PathN.AddPoint( N );
  }
  StraightLine2d( Gray, M, O1, THIN );
  StraightLine2d( Gray, M, O2, THIN );
  // the rods, hinged together at N, through the hinges P1, P2 and the sleeves Q1, Q2
  V2d d1 = Q1 - N, d2 = Q2 - N;
  d1.Normalize( );
  d2.Normalize( );
  StraightLine2d( Black, N, Q1 + 1.5 * d1, THICK );
  StraightLine2d( Black, N, Q2 + 1.5 * d2, THICK );
  M.Mark( Red, 0.18 );
  N.Mark( Magenta, 0.18 );
  P1.Mark( Black, 0.14, 0.07 );
  P2.Mark( Black, 0.14, 0.07 );
  Q1.Mark( Blue, 0.2, 0.1 );
  Q2.Mark( Blue, 0.2, 0.1 );
  M.AttachString( Red, -0.6, 0.3, "M" );
  N.AttachString( Magenta, 0.3, 0.3, "N" );
}

void Scene::Init( )
{
  PathM.Def( Red, 3000 );
  PathN.Def( Magenta, 3000 );
  T = 0;
  Delta = 0.02;
  AllowRestart( );
}

void Scene::Draw( )
{
  S.Draw( Black, -9, 9, MEDIUM );
  O1.Mark( Black, 0.2, 0.1 );
  O2.Mark( Black, 0.2, 0.1 );
  O1.AttachString( Black, 0.3, 0.2, "O1" );
  O2.AttachString( Black, 0.3, 0.2, "O2" );
  PathM.Draw( THIN );
  PathN.Draw( THIN );
  ComputeAndMark( PathPoint( T ), false );
  if ( Invalid )
    PrintString( Red, -13, 8.5, "invalid position of the mechanism" );
}

void Scene::Animate( )
{
  P2d X = PathPoint( T );
  // M may not pass the guiding line: there the mechanism would jump
  if ( S.Distance( X ) < 0.3 )
    Delta = -Delta;
  ComputeAndMark( X, true );  // records the paths (drawn in the next frame)
  T += Delta;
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
