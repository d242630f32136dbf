// pole_and_polar: the polarity of a conic — the polar q of a point Q on the polar p of P passes
// through P, and the poles of the lines through Q run on q (handbook 2.5, Example 2.30, Figure 2.43).
#include "opengeom.h"

Conic C;
V2d Dir; // direction vector for animation

void Scene::Init( )
{
  // define conic through a pair of conjugate diameters.
  C.Def( Black, 100, Origin2d, P2d( 5, 0 ), P2d( 0, 3 ) );
  Dir.Def( 0, 1 );
}

void Scene::Draw( )
{
  // define point P and determine its polar p
  P2d P;
  P.Def( 6, 5 );
  StrL2d p;
  p = C.GetPolar( P );

  // determine point on polar and inside conic and get its polar
  P2d S1, S2;
  if ( !C.SectionWithStraightLine( p, S1, S2 ) )
    SafeExit( "P is outside the conic!" );
  const Real f = 0.8;
  P2d Q;
  Q = f * S1 + ( 1 - f ) * S2;
  StrL2d q;
  q = C.GetPolar( Q );
  q.Draw( Green, -10, 10, MEDIUM );

  // get some line through Q and find its pole T;
  // T must be situated on the polar q of Q
  StrL2d t;
  t.Def( Q, Dir );
  P2d T;
  T = C.GetPole( t );

  // The conic, P with its tangents and their points of contact, and Q are what the picture is
  // about; the lines run on without bound, and so does T, the pole of t, when t turns through
  // the centre of the conic (drawn after the conic, the tangents from T stay outside the brackets).
  Essential( true );
  C.Draw( THICK );
  Essential( false );
  p.Draw( Red, -10, 10, MEDIUM );
  t.Draw( Blue, -10, 10, THIN );
  Essential( true );
  StraightLine2d( Red, P, S1, THIN );  // the tangents from P
  StraightLine2d( Red, P, S2, THIN );
  Essential( false );
  P2d T1, T2;  // the tangents from T touch the conic on t
  if ( C.SectionWithStraightLine( t, T1, T2 ) == 2 )
  {
    StraightLine2d( Blue, T, T1, THIN );
    StraightLine2d( Blue, T, T2, THIN );
    T1.Mark( Blue, 0.12 );
    T2.Mark( Blue, 0.12 );
  }
  Essential( true );
  S1.Mark( Red, 0.12 );
  S2.Mark( Red, 0.12 );
  P.Mark( Red, 0.2, 0.1 );
  Q.Mark( Green, 0.2, 0.1 );
  Essential( false );
  T.Mark( Blue, 0.2, 0.1 );
  // the names of the text: points beside their marks, p and q 7 units from their points nearest
  // to the centre of the picture (T only while it is in the picture: it runs off to infinity
  // when t passes the centre of the conic)
  P.AttachString( Red, 0.3, 0.25, "P" );
  Q.AttachString( Green, 0.3, 0.25, "Q" );
  if ( T.x > -9.5 && T.x < 11 && T.y > -6.5 && T.y < 9 )
    T.AttachString( Blue, 0.3, 0.25, "T" );
  P2d Xp = p.NormalProjectionOfPoint( Origin2d ) + 7 * p.GetDir( );
  P2d Xq = q.NormalProjectionOfPoint( Origin2d ) + 7 * q.GetDir( );
  Xp.AttachString( Red, 0.3, 0.2, "p" );
  Xq.AttachString( Green, 0.3, 0.2, "q" );
  // t turns about Q: its name on the side of Q away from the names of p and q
  P2d Xt = Q + 5.5 * t.GetDir( ), Xt2 = Q - 5.5 * t.GetDir( );
  if ( fmin( Xt2.Distance( Xp ), Xt2.Distance( Xq ) ) > fmin( Xt.Distance( Xp ), Xt.Distance( Xq ) ) )
    Xt = Xt2;
  Xt.AttachString( Blue, 0.3, 0.2, "t" );
}

void Scene::Animate( )
{
  Dir.Rotate( 1.2 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // the conic (semi-axes 5 and 3) and P = ( 6, 5 ) with its tangents
    xyCoordinates( -9.5, 11.0, -6.5, 9.0 );
  }
}
