// cross_ratio: the cross ratio (A, B; C, D) = (AC · BD) / (BC · AD) of four collinear points is
// kept by every central projection — the point row on g is projected from Z1 onto g1 and from Z2
// onto g2, and all three rows show the same value; the cross ratio of the four rays from Z1 too.
// On the right, the complete quadrangle KLMN constructs the fourth harmonic point D of C with
// respect to A and B: (A, B; C, D) = −1, whatever the quadrangle (handbook 5.2, projective geometry).
#include "opengeom.h"

P2d A, B, C, D;       // the point row on g
StrL2d g;
P2d Z1, Z2;           // the centres of the two perspectivities
Real Phi;             // the turning angle of g1: it swings, so that no ray from Z1 becomes
                      // parallel to g1 (then a point of the row would go to infinity)
Real T;
P2d HA, HB, HC;       // the harmonic construction
Real Psi;

// The point where the ray from Z through P meets the line l.
P2d Project( const P2d &Z, const P2d &P, const StrL2d &l )
{
  return StrL2d( Z, P ) * l;
}

void ShowRow( const Color &col, const P2d &a, const P2d &b, const P2d &c, const P2d &d, const char *name )
{
  a.Mark( col, 0.22, 0.1 );
  b.Mark( col, 0.22, 0.1 );
  c.Mark( col, 0.22, 0.1 );
  d.Mark( col, 0.22, 0.1 );
  StrL2d row( a, d );
  // the carrier through all four points, a little beyond
  Real t[4] = { 0, row.GetParameter( b ), row.GetParameter( c ), row.GetParameter( d ) };
  Real t0 = t[ 0 ], t1 = t[ 0 ];
  for ( int i = 1; i < 4; i++ )
  {
    t0 = t[ i ] < t0 ? t[ i ] : t0;
    t1 = t[ i ] > t1 ? t[ i ] : t1;
  }
  row.Draw( col, t0 - 1.5, t1 + 1.5, MEDIUM );
  P2d label = row.InBetweenPoint( t1 + 1.8 );
  PrintString( col, label.x, label.y, "%s: %.4f", name, CrossRatio( a, b, c, d ) );
}

void Scene::Init( )
{
  A( -17, -9 ); B( -13, -9 ); C( -10, -9 ); D( -4, -9 );
  g.Def( A, D );
  Z1( -13, 5 );
  Z2( -3, 9 );
  Phi = 0;
  T = 0;
  HA( 7, -8 ); HB( 18, -8 ); HC( 9, -8 );
  Psi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // --- left: the cross ratio survives two perspectivities
  StrL2d g1( P2d( -12, -2 ), V2d( cos( Arc( 20 + Phi ) ), sin( Arc( 20 + Phi ) ) ) );
  StrL2d g2( P2d( -8.5, 2 ), V2d( cos( Arc( 170 + 12 * sin( Arc( Phi ) ) ) ), sin( Arc( 170 + 12 * sin( Arc( Phi ) ) ) ) ) );
  P2d A1 = Project( Z1, A, g1 ), B1 = Project( Z1, B, g1 ), C1 = Project( Z1, C, g1 ), D1 = Project( Z1, D, g1 );
  P2d A2 = Project( Z2, A1, g2 ), B2 = Project( Z2, B1, g2 ), C2 = Project( Z2, C1, g2 ), D2 = Project( Z2, D1, g2 );

  const P2d *row0[4] = { &A, &B, &C, &D }, *row1[4] = { &A1, &B1, &C1, &D1 }, *row2[4] = { &A2, &B2, &C2, &D2 };
  for ( int i = 0; i < 4; i++ )
  {
    StraightLine2d( LightGray, Z1, *row0[ i ], THIN );
    StraightLine2d( LightGray, Z1, *row1[ i ], THIN );
    StraightLine2d( LightOrange, Z2, *row1[ i ], THIN );
    StraightLine2d( LightOrange, Z2, *row2[ i ], THIN );
  }
  ShowRow( Black, A, B, C, D, "g" );
  ShowRow( Blue, A1, B1, C1, D1, "g1" );
  ShowRow( DarkGreen, A2, B2, C2, D2, "g2" );
  Z1.Mark( Red, 0.3, 0.15 );
  Z2.Mark( Orange, 0.3, 0.15 );
  Z1.AttachString( Red, -1.6, 0.4, "Z1" );
  Z2.AttachString( Orange, 0.5, 0.4, "Z2" );
  A.AttachString( Black, -0.4, -1.2, "A" );
  B.AttachString( Black, -0.4, -1.2, "B" );
  C.AttachString( Black, -0.4, -1.2, "C" );
  D.AttachString( Black, -0.4, -1.2, "D" );
  StrL2d a( Z1, A ), b( Z1, B ), c( Z1, C ), d( Z1, D );
  PrintString( Black, -19, 10.5, "(A, B; C, D) = (AC BD) / (BC AD) under perspectivities" );
  PrintString( Red, -19, -11.3, "(a, b; c, d) of the rays from Z1: %.4f", CrossRatio( a, b, c, d ) );

  // --- right: the fourth harmonic point by a complete quadrangle K L M N whose diagonal points
  // are A (KL ∩ MN), B (KM ∩ LN) and a third one on KN; the side LM passes through C.
  StrL2d h( HA, HB );
  P2d K( 9 + 1.5 * sin( Arc( Psi ) ), 2 + 0.8 * cos( Arc( Psi ) ) );
  const Real slant = 110 + 6 * sin( Arc( 1.7 * Psi ) );
  StrL2d throughC( HC, V2d( cos( Arc( slant ) ), sin( Arc( slant ) ) ) );
  P2d L = throughC * StrL2d( K, HA );
  P2d M = throughC * StrL2d( K, HB );
  P2d N = StrL2d( HA, M ) * StrL2d( HB, L );
  P2d D0 = StrL2d( K, N ) * h;  // constructed with the ruler only
  CompleteQuadrangle Q;
  Q.Def( K, L, M, N );  // its diagonal points: A, B and KN ∩ LM
  P2d Diag3 = *Q.DiagonalPoint( 3 );
  StraightLine2d( Blue, HA, K, MEDIUM );
  StraightLine2d( Blue, HB, K, MEDIUM );
  StraightLine2d( Blue, HA, M, MEDIUM );
  StraightLine2d( Blue, HB, L, MEDIUM );
  StraightLine2d( Green, HC, L.Distance( HC ) > M.Distance( HC ) ? L : M, MEDIUM );
  StraightLine2d( Red, K, D0, MEDIUM );
  h.Draw( Black, -1.5, HA.Distance( HB ) + 1.5, MEDIUM );
  K.Mark( Blue, 0.2, 0.1 );
  L.Mark( Blue, 0.2, 0.1 );
  M.Mark( Blue, 0.2, 0.1 );
  N.Mark( Blue, 0.2, 0.1 );
  K.AttachString( Blue, 0.4, 0.3, "K" );
  L.AttachString( Blue, 0.4, -0.9, "L" );
  M.AttachString( Blue, 0.4, 0.2, "M" );
  N.AttachString( Blue, -1.2, 0.3, "N" );
  HA.Mark( Black, 0.22, 0.1 );
  HB.Mark( Black, 0.22, 0.1 );
  HC.Mark( Black, 0.22, 0.1 );
  D0.Mark( Red, 0.3, 0.15 );
  Diag3.Mark( Green, 0.2, 0.1 );
  HA.AttachString( Black, -0.4, -1.2, "A" );
  HB.AttachString( Black, -0.4, -1.2, "B" );
  HC.AttachString( Black, -0.4, -1.2, "C" );
  D0.AttachString( Red, -0.4, -1.2, "D" );
  PrintString( Black, 4, 10.5, "the fourth harmonic point D of C" );
  PrintString( Red, 4, -10, "(A, B; C, D) = %.6f", CrossRatio( HA, HB, HC, D0 ) );
  P2d H = HarmonicConjugate( HA, HB, HC );
  PrintString( Gray, 4, -11.3, "HarmonicConjugate( A, B, C ) - D: %.0e", H.Distance( D0 ) );
}

void Scene::Animate( )
{
  T += 1;
  Phi = -12.5 + 17.5 * sin( Arc( T ) );  // g1 from -10° to 25°, away from Z2 too
  Psi += 2;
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
