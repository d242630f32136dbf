// tube_knot: a pipe round a trefoil knot (TubeSurface). Its rotation-minimizing frame comes back
// turned about the tangent after one round — the holonomy, printed above; spread evenly over the
// knot, the pipe closes without a seam. The four stripes along the pipe follow the frame; a ring
// of the pipe runs round the knot (sweeps, chapter 3).
#include "opengeom.h"

class Trefoil: public ParamCurve3d
{
public:
  virtual P3d CurvePoint( Real t )
  {
    return P3d( 2 * ( sin( t ) + 2 * sin( 2 * t ) ), 2 * ( cos( t ) - 2 * cos( 2 * t ) ), -2 * sin( 3 * t ) );
  }
  virtual V3d FirstDerivative( Real t )
  {
    return V3d( 2 * ( cos( t ) + 4 * cos( 2 * t ) ), 2 * ( -sin( t ) + 4 * sin( 2 * t ) ), -6 * cos( 3 * t ) );
  }
  virtual V3d SecondDerivative( Real t )
  {
    return V3d( 2 * ( -sin( t ) - 8 * sin( 2 * t ) ), 2 * ( -cos( t ) + 8 * cos( 2 * t ) ), 18 * sin( 3 * t ) );
  }
  virtual V3d ThirdDerivative( Real t )
  {
    return V3d( 2 * ( -cos( t ) - 16 * cos( 2 * t ) ), 2 * ( sin( t ) - 16 * sin( 2 * t ) ), 54 * cos( 3 * t ) );
  }
};

Trefoil Knot;
TubeSurface Tube;
Real U;

void Scene::Init( )
{
  Knot.Def( Black, 300, 0, 2 * PI );
  Tube.Def( Orange, 361, 49, Knot, 0.8 );
  U = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Tube.Shade( SMOOTH, REFLECTING );
  for ( int k = 0; k < 4; k++ )
    Tube.VLine( k % 2 ? DarkGreen : DarkBlue, k * PI / 2, MEDIUM );
  Tube.ULine( Black, U, THICK );
  PrintString( Black, -13, 9, "pipe of radius %.1f round a trefoil knot", Tube.GetRadius( ) );
  PrintString( Black, -13, 8, "holonomy of the rotation-minimizing frame: %.2f degrees, spread over the knot",
               Deg( Tube.Holonomy( ) ) );
}

void Scene::Animate( )
{
  U += 2 * PI / 240;
  if ( U > 2 * PI )
    U -= 2 * PI;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 8, -17, 20 );
}
