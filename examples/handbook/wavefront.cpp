// wavefront: waves from a source E are reflected on a curve c; after the reflection the wave fronts
// are offset curves of the orthonomic o of c with respect to E. Here c is an ellipse and E one of
// its foci, so the reflected fronts are circles about the other focus F (handbook 2.2,
// Example 2.16, Figures 2.16 and 2.17).
#include "opengeom.h"

const Real A = 7, B = 5;                  // the ellipse's semi-axes
const P2d E( -sqrt( A * A - B * B ), 0 ); // the wave source: a focus
const P2d F( sqrt( A * A - B * B ), 0 );  // the other focus
const Real U1 = Arc( -100 ), U2 = Arc( 100 );  // the reflecting arc
const Real T1 = 0, T2 = 13.5;             // fronts are shown for times T1 … T2
const int M = 240;                        // points a front
const int N = 18;                         // fronts
const int SpeedFactor = 12;               // frames a front needs to move on to the next one's place
const Real Step = ( T2 - T1 ) / N;        // time between two fronts
Real Delta;                               // the parameter of the animation
L2d U[N];                                 // the N wave fronts

class Ellipse: public ParamCurve2d
{
public:
  P2d CurvePoint( Real u )
  {
    return P2d( A * cos( u ), B * sin( u ) );
  }
};
Ellipse refl_curve;
L2d Orthonomic;

// The point of the front at time t that started towards the curve point of parameter u: reflected
// in the tangent there once it has reached the curve. The u-lines are the wave fronts.
P2d WaveFront( Real t, Real u )
{
  P2d P, Q;
  Q = refl_curve.CurvePoint( u );
  V2d dir = Q - E;
  dir.Normalize( );
  P = E + t * dir;
  if ( t > E.Distance( Q ) )
    P.Reflect( refl_curve.Tangent( u ) );
  return P;
}

void Scene::Init( )
{
  refl_curve.Def( Black, 200, U1, U2 );
  Orthonomic.Def( Gray, 400 );
  refl_curve.GetOrtho( E, U1, U2, Orthonomic );
  Delta = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  ShowAxes2d( Green, -10, 16, -7, 7 );
  Orthonomic.Draw( THIN );
  // define and draw N wave fronts with M points each
  int i = 0, j = 0;
  for ( i = 0; i < N; i++ )
  {
    // (the handbook lets the fronts start one after the other; here all N are there from the
    // first frame, which is the gallery's picture, and move on by one front's place in
    // SpeedFactor frames)
    U[i].Def( Blue, M );
    Real t0 = T1 + i * ( T2 - T1 ) / N;
    for ( j = 1; j <= M; j++ )
    {
      Real u0 = U1 + ( j - 1 ) * ( U2 - U1 ) / ( M - 1 );
      U[i][j] = WaveFront( t0 + Step * Delta / SpeedFactor, u0 );
    }
    // the first front is still a point at the start of each cycle
    if ( t0 + Step * Delta / SpeedFactor > 0 )
      U[i].Draw( THIN );
  }
  // The reflecting curve with the source and the other focus is what the picture is about; the
  // fronts spread out of the picture, and the orthonomic, the circle of radius 2A about F, is
  // larger than it.
  Essential( true );
  refl_curve.Draw( THICK );
  E.Mark( Red, 0.2, 0.1 );
  F.Mark( Green, 0.15 );
  Essential( false );
  E.AttachString( Red, -0.3, 0.4, "E" );
  F.AttachString( DarkGreen, 0.2, 0.3, "F" );
  PrintString( Gray, 9.5, -6.5, "orthonomic o" );
}

void Scene::Animate( )
{
  Delta = FrameNum( ) % SpeedFactor;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -11.0, 17.0, -9.0, 9.0 );
  }
}
