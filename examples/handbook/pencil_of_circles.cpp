// pencil_of_circles: the pencil of circles through A and B and the orthogonal pencil; any two
// circles of the two pencils meet at right angles (handbook 2.1, Example 2.13, Figure 2.13).
#include "opengeom.h"

const Real R = 4;
const P2d A( -R, 0 ), B( R, 0 );
const int CircNum = 20;
const Real Delta = 2 * R / CircNum;
Circ2d C0;  // the circle with diameter AB
Circ2d RedCircle, GreenCircle;
PulsingReal X, Y;

void Scene::Init( )
{
  C0.Def( Black, Origin2d, R );
  // The two moving circles stay in the window: the green one reaches from X to R² / X, the red
  // one from Y down to −R² / Y (the pencils' members grow without bound as X, Y approach 0).
  X.Def( 0.3 * R, 0.02, 0.3 * R, 0.9 * R, HARMONIC );
  Y.Def( 1.2 * R, 0.04, 0.4 * R, 2.5 * R, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  Circ2d circ;
  P2d C, D;
  int i;
  Real t;

  // t runs over [−R, R) in steps of Delta = 2R / CircNum, as in the handbook: the circle through
  // A, B and (0, t) also passes through (0, −R²/t), which lies outside that range, and the circle
  // with diameter (t, 0), (R²/t, 0) likewise, so that no circle is drawn twice. The half step
  // keeps C off the line AB (loop 1) and off the centre, whose circle would be a line (loop 2).
  t = -0.5 * Delta * CircNum + 0.5 * Delta;
  for ( i = 0; i < CircNum; i++, t += Delta )
  {
    C.Def( 0, t );
    circ.Def( LightRed, A, B, C );
    circ.Draw( THIN );
  }
  t = -0.5 * Delta * CircNum + 0.5 * Delta;
  for ( i = 0; i < CircNum; i++, t += Delta )
  {
    C.Def( t, 0 );
    D = C0.InvertPoint( C );
    D.Def( 0.5 * ( C.x + D.x ), 0.5 * ( C.y + D.y ) );
    circ.Def( LightGreen, D, D.Distance( C ) );
    circ.Draw( THIN );
  }

  // The two pencils run on without bound; the picture is about the two circles that meet at
  // right angles, their centres and common points, and the base points A and B.
  Essential( true );
  t = X.Next( );
  C.Def( t, 0 );
  D = C0.InvertPoint( C );
  D.Def( 0.5 * ( C.x + D.x ), 0.5 * ( C.y + D.y ) );
  GreenCircle.Def( Green, D, D.Distance( C ) );
  GreenCircle.Draw( MEDIUM );

  t = Y.Next( );
  C.Def( 0, t );
  RedCircle.Def( Red, A, B, C );
  RedCircle.Draw( MEDIUM );

  i = RedCircle.SectionWithCircle( GreenCircle, C, D );
  if ( i == 2 )
  {
    // the radius of each circle to a common point is the tangent of the other
    StraightLine2d( Red, RedCircle.GetCenter( ), C, THIN );
    StraightLine2d( Red, RedCircle.GetCenter( ), D, THIN );
    StraightLine2d( Green, GreenCircle.GetCenter( ), C, THIN );
    StraightLine2d( Green, GreenCircle.GetCenter( ), D, THIN );
    C.Mark( Black, 0.2, 0.1 );
    D.Mark( Black, 0.2, 0.1 );
  }
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  RedCircle.GetCenter( ).Mark( Red, 0.15 );
  GreenCircle.GetCenter( ).Mark( Green, 0.15 );
  Essential( false );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -10.0, 10.0 );
  }
}
