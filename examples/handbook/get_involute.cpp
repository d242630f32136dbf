// get_involute: the involute of a circle — a thread unwound from it (handbook 2.1, Example 2.10, Figure 2.10 right).
#include "opengeom.h"

class MyCircle: public ParamCurve2d
{
public:
  P2d CurvePoint( Real u )
  {
    return P2d( 2.5 * cos( u ), 2.5 * sin( u ) );
  }
};
MyCircle Circle;
L2d Involute;
Real U;

void Scene::Init( )
{
  Circle.Def( Black, 100, 0, 2 * PI );
  Involute.Def( Red, 300 );
  Circle.GetInvolute( 0, 0, 2 * PI, Involute );
  U = 0.05;
}

void Scene::Draw( )
{
  Circle.Draw( THICK );
  Involute.Draw( MEDIUM );
  // the unwound thread: tangent segment of the length of the arc from the cusp
  P2d Q = Circle.CurvePoint( U );
  P2d I = Circle.Tangent( U ).InBetweenPoint( -Circle.ArcLength( 0, U ) );
  StraightLine2d( Blue, Q, I, MEDIUM );
  Q.Mark( Black, 0.15, 0.08 );
  I.Mark( Red, 0.2, 0.1 );
}

void Scene::Animate( )
{
  U += 0.03;
  if ( U > 2 * PI )
    U = 0.05;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -16.0, 8.0, -16.5, 8.5 );  // the whole involute: u from 0 to 2π
  }
}
