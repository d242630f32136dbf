// class_curve2: two congruent ellipses generate a class curve of class four — from an astroid
// (Y = 0) to Steiner's cycloid (Y = ±(A − B)) (handbook 2.7, Example 2.41, Figure 2.65).
#include "opengeom.h"

const Real A = 7, B = 3;
Real Y;
PulsingReal PulseY;
Conic Ell1, Ell2;

class MyClassCurve: public ClassCurve2d
{
public:
  StrL2d Tangent( Real u )
  {
    P2d P( A * cos( u ), B * sin( u ) );
    P2d Q( B * cos( u ), A * sin( u ) - Y );
    return StrL2d( P, Q );
  }
};
MyClassCurve ClassCurve;

void Scene::Init( )
{
  PulseY.Def( 0, 0.03, A - B, B - A, HARMONIC );
  Y = 0;
  Ell1.Def( Red, 100, Origin2d, P2d( A, 0 ), P2d( 0, B ) );
  AllowRestart( );
}

void Scene::Draw( )
{
  Xaxis2d.Draw( Black, -15, 15, THIN );
  Yaxis2d.Draw( Black, -18, 18, THIN );
  ClassCurve.Def( Blue, 100, -PI, PI );
  ClassCurve.Draw( THICK, 100 );
  Ell1.Draw( MEDIUM );
  Ell2.Def( Green, 100, P2d( 0, -Y ), P2d( B, -Y ), P2d( 0, A - Y ) );
  Ell2.Draw( MEDIUM );
}

void Scene::Animate( )
{
  Y = PulseY.Next( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // the Steiner cycloids of Y = ±(A − B) reach y = ∓17
    xyCoordinates( -16.0, 16.0, -17.5, 17.5 );
  }
}
