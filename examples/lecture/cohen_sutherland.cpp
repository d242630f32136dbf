// cohen_sutherland: random segments clipped at a window — the parts inside drawn thick, the
// end points' code words printed (lecture 3.3, Figs. 3.16–3.22).
#include "opengeom.h"

const RealRect Window = { -4, 4, -3, 3 };
RandNum Rnd;
P2d A[12], B[12];

void Scene::Init( )
{
  Rnd.Def( -9, 9 );
  // the end points A, whose code words are printed, spread round the window so that no two words
  // meet (they turn together); the other ends anywhere
  RandNum jitter( -8, 8 );
  for ( int i = 0; i < 12; i++ )
  {
    A[i].Def( i % 2 ? 8.0 : 5.5, 0 );
    A[i].Rotate( Origin2d, 30 * i + jitter( ) );
    B[i].Def( Rnd( ), Rnd( ) * 0.8 );
  }
  AllowRestart( );
}

void Scene::Draw( )
{
  Poly2d w;
  w.Def( LightGray, 4, FILLED );
  w[1] = P2d( Window.l, Window.b );
  w[2] = P2d( Window.r, Window.b );
  w[3] = P2d( Window.r, Window.t );
  w[4] = P2d( Window.l, Window.t );
  w.Draw( MEDIUM );
  for ( int i = 0; i < 12; i++ )
  {
    StraightLine2d( Gray, A[i], B[i], THIN );
    P2d a = A[i], b = B[i];
    if ( clipSegment( a, b, Window ) )
    {
      StraightLine2d( Red, a, b, THICK );
      a.Mark( Red, 0.12 );
      b.Mark( Red, 0.12 );
    }
    char code[8];
    unsigned char c = OutCode( A[i], Window );
    sprintf( code, "%d%d%d%d", ( c >> 3 ) & 1, ( c >> 2 ) & 1, ( c >> 1 ) & 1, c & 1 );
    A[i].AttachString( Blue, 0.15, 0.15, code );
    A[i].Mark( Blue, 0.1 );
  }
  PrintString( Black, -11, 9, "code words: below right above left" );
}

void Scene::Animate( )
{
  for ( int i = 0; i < 12; i++ )
  {
    A[i].Rotate( Origin2d, 0.5 );
    B[i].Rotate( P2d( 1, 1 ), -0.7 );
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    xyCoordinates( -12, 12, -10, 10 );
}
