// steiner_conic: Steiner's generation of a conic — two projective pencils of lines with centres U
// and V (three pairs of corresponding lines fix the projectivity) meet in the points of a conic
// through U and V. Dually, the lines joining corresponding points of two projective point rows
// envelop a conic that touches both carriers — here a parabola, as the points at infinity
// correspond (handbook 5.2, projective geometry).
#include "opengeom.h"

ProjScale2d PencilU, PencilV, Row1, Row2;
Projectivity2d Pencils, Rows;
Conic PointConic, LineConic;
Real Phi;
const int N = 240;
P2d Trace[ N ];
int Traced;

void Scene::Init( )
{
  const P2d U( -14, -4 ), V( -4, -6 );
  // three pairs a_i ↔ b_i
  PencilU.DefPencil( U, P2d( -12, 4 ), P2d( -8, 2 ), P2d( -6, -1 ) );
  PencilV.DefPencil( V, P2d( -15, 3 ), P2d( -9, 6 ), P2d( -4, 5 ) );
  Pencils.Def( PencilU, PencilV );
  PointConic = Pencils.SteinerConic( Blue );

  // two carriers through S = (3, −8); the reference points run in opposite senses, evenly
  // (the points at infinity correspond: the envelope is a parabola)
  const P2d S( 3, -8 );
  const V2d d1( 1, 0 ), d2 = V2d( 0.35, 1 ).Normalized( );
  Row1.Def( S + 2 * d1, S + 7 * d1, S + 12 * d1 );
  Row2.Def( S + ( 16 - 16.0 / 7 ) * d2, S + 8 * d2, S + 16.0 / 7 * d2 );
  Rows.Def( Row1, Row2 );
  LineConic = Rows.SteinerConic( DarkGreen );
  Phi = 0;
  Traced = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // --- left: point generation by two pencils
  const P2d U = PencilU.GetCenter( ), V = PencilV.GetCenter( );
  const Color pair[3] = { Red, Orange, Magenta };
  for ( int i = 1; i <= 3; i++ )
  {
    P2d S = Pencils.GeneratedPoint( PencilU.GetLine( i ) );
    StraightLine2d( pair[ i - 1 ], U, S, MEDIUM );
    StraightLine2d( pair[ i - 1 ], V, S, MEDIUM );
    S.Mark( pair[ i - 1 ], 0.25, 0.12 );
  }
  PointConic.Draw( THICK );
  // the moving pair of corresponding lines x ↔ y and their common point X
  StrL2d x = PencilU.LineAt( Phi );
  StrL2d y = Pencils.MapLine( x );
  for ( int i = 1; i < Traced; i++ )
    if ( Trace[ i - 1 ].Distance( Trace[ i ] ) < 2 )  // not across a branch at infinity
      StraightLine2d( LightBlue, Trace[ i - 1 ], Trace[ i ], VERY_THICK );
  if ( !x.IsParallel( y, 1e-3 ) )
  {
    P2d X = Pencils.GeneratedPoint( x );
    if ( X.Distance( U ) < 40 )
    {
      StraightLine2d( Black, U, X, THIN );
      StraightLine2d( Black, V, X, THIN );
      X.Mark( Black, 0.3, 0.15 );
      PrintString( Black, -19, 9.0, "conic through U, V: %.1e", PointConic.Value( X ) );
    }
  }
  U.Mark( Blue, 0.3, 0.15 );
  V.Mark( Blue, 0.3, 0.15 );
  U.AttachString( Blue, -1.4, -1.0, "U" );
  V.AttachString( Blue, 0.4, -1.0, "V" );
  PrintString( Blue, -19, 10.5, "two projective pencils U, V" );

  // --- right: line generation by two point rows
  Row1.GetLine( ).Draw( Black, -4, 14, MEDIUM );
  Row2.GetLine( ).Draw( Black, -5, 15, MEDIUM );
  Rows.DrawLinesOfIncidence( LightGreen, -3, 14, 34, THIN );
  for ( int i = 1; i <= 3; i++ )
  {
    StraightLine2d( pair[ i - 1 ], Row1.GetPoint( i ), Rows.MapPoint( Row1.GetPoint( i ) ), MEDIUM );
    Row1.GetPoint( i ).Mark( pair[ i - 1 ], 0.25, 0.12 );
    Rows.MapPoint( Row1.GetPoint( i ) ).Mark( pair[ i - 1 ], 0.25, 0.12 );
  }
  LineConic.Draw( THICK );
  const Real t = 5 + 7 * sin( Arc( 2 * Phi ) );
  P2d X = Row1.PointAt( t );
  P2d Y = Rows.MapPoint( X );
  StraightLine2d( Black, X, Y, MEDIUM );
  X.Mark( Black, 0.3, 0.15 );
  Y.Mark( Black, 0.3, 0.15 );
  PrintString( DarkGreen, 1, 10.5, "two projective point rows" );
}

void Scene::Animate( )
{
  // remember the generated point for the trace (a new trace after half a turn)
  StrL2d x = PencilU.LineAt( Phi );
  StrL2d y = Pencils.MapLine( x );
  if ( !x.IsParallel( y, 1e-3 ) )
  {
    P2d X = Pencils.GeneratedPoint( x );
    if ( X.Distance( PencilU.GetCenter( ) ) < 40 && Traced < N )
      Trace[ Traced++ ] = X;
  }
  Phi += 0.75;
  if ( Phi >= 180 )
  {
    Phi -= 180;
    Traced = 0;
  }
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
