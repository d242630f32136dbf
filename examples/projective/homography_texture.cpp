// homography_texture: the collineation (homography) given by four pairs of points P_i → Q_i maps
// a picture on the rectangle P1 P2 P3 P4 into the quadrangle Q1 Q2 Q3 Q4 — as a photograph of a
// painting on a wall in perspective. Straight lines stay straight (the grid), midpoints do not:
// the image of the rectangle's centre is the meet of the diagonals, not their midpoint. The
// corners Q_i wander (handbook 5.2, projective geometry).
#include "opengeom.h"

TextureMap Dog;
P2d P[ 4 ], Q0[ 4 ];
Real Phi;

void Scene::Init( )
{
  Dog.LoadFromBitmapFile( "dog.png" );
  P[ 0 ]( -18, -6 ); P[ 1 ]( -8, -6 ); P[ 2 ]( -8, 4 ); P[ 3 ]( -18, 4 );
  Q0[ 0 ]( -2, -8 ); Q0[ 1 ]( 16, -5 ); Q0[ 2 ]( 14, 6 ); Q0[ 3 ]( 0, 9 );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  P2d Q[ 4 ];
  for ( int i = 0; i < 4; i++ )
    Q[ i ] = Q0[ i ] + V2d( 1.5 * cos( Arc( Phi + 90 * i ) ), 1.5 * sin( Arc( 2 * Phi + 70 * i ) ) );
  Collineation2d H;
  H.Def( P, Q );

  // the picture on its rectangle and in the image quadrangle
  H.ShadeWithTexture( Dog, P[ 0 ].x, P[ 1 ].x, P[ 0 ].y, P[ 2 ].y );
  Poly2d rect;
  rect.Def( Black, 4, P );
  rect.ShadeWithTexture( Dog );
  rect.Draw( THICK );
  Poly2d quad = H.Map( rect );
  quad.Draw( THICK );

  // a grid of lines and its image
  const int n = 5;
  for ( int i = 1; i < n; i++ )
  {
    const Real s = ( Real ) i / n;
    P2d a = P[ 0 ] + s * ( P[ 1 ] - P[ 0 ] ), b = P[ 3 ] + s * ( P[ 2 ] - P[ 3 ] );
    P2d c = P[ 0 ] + s * ( P[ 3 ] - P[ 0 ] ), d = P[ 1 ] + s * ( P[ 2 ] - P[ 1 ] );
    StraightLine2d( Gray, a, b, THIN );
    StraightLine2d( Gray, c, d, THIN );
    StraightLine2d( DarkGray, H.Map( a ), H.Map( b ), THIN );
    StraightLine2d( DarkGray, H.Map( c ), H.Map( d ), THIN );
  }
  // the diagonals: their meet is the image of the centre
  StraightLine2d( Blue, P[ 0 ], P[ 2 ], MEDIUM );
  StraightLine2d( Blue, P[ 1 ], P[ 3 ], MEDIUM );
  StraightLine2d( Blue, Q[ 0 ], Q[ 2 ], MEDIUM );
  StraightLine2d( Blue, Q[ 1 ], Q[ 3 ], MEDIUM );
  P2d M = 0.5 * ( P[ 0 ] + P[ 2 ] );
  H.Map( M ).Mark( Red, 0.3, 0.15 );
  M.Mark( Red, 0.3, 0.15 );
  P2d MQ = 0.5 * ( Q[ 0 ] + Q[ 2 ] );
  MQ.Mark( Gray, 0.2 );

  const char *pn[4] = { "P1", "P2", "P3", "P4" }, *qn[4] = { "Q1", "Q2", "Q3", "Q4" };
  for ( int i = 0; i < 4; i++ )
  {
    P[ i ].Mark( Black, 0.3, 0.15 );
    Q[ i ].Mark( Black, 0.3, 0.15 );
    P[ i ].AttachString( Black, i == 1 || i == 2 ? 0.4 : -1.6, i < 2 ? -1.1 : 0.4, pn[ i ] );
    Q[ i ].AttachString( Black, i == 1 || i == 2 ? 0.4 : -1.6, i < 2 ? -1.1 : 0.4, qn[ i ] );
  }
  PrintString( Black, -19, 10.5, "homography from four pairs P_i -> Q_i" );
  PrintString( Gray, -19, -11, "the image of the centre is the meet of the diagonals" );
}

void Scene::Animate( )
{
  Phi += 2;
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
