// confocal_conics: the families of confocal ellipses and hyperbolas, which meet at right angles
// (handbook 2.1, Example 2.14, Figure 2.14).
#include "opengeom.h"

const Real E = 5;
const P2d F1( -E, 0 ), F2( E, 0 );

const int ConicNum = 15;
Conic Ell[ConicNum], Hyp[ConicNum];

Conic RedConic, GreenConic;
PulsingReal X, Y;

void Scene::Init( )
{
  // define background hyperbolas
  int i, j = ConicNum - 2;
  Real delta = E / ( ConicNum - 1 );
  Real t = -E + delta;
  for ( i = 0; i < j; i++, t += delta )
  {
    if ( fabs( t ) < 1e-9 )  // the y-axis is drawn as the degenerate member
      t += 0.5 * delta;
    Hyp[i].Def( LightGreen, 200, P2d( t, 0 ), F1, F2, HYPERBOLA );
  }
  Hyp[ConicNum - 2].Def( LightGreen, 200, P2d( 0.05 - E, 0 ), F1, F2, HYPERBOLA );
  Hyp[ConicNum - 1].Def( LightGreen, 200, P2d( E - 0.05, 0 ), F1, F2, HYPERBOLA );

  // define background ellipses
  delta = 1;
  t = 0.5 * delta;
  for ( i = 0; i < ConicNum; i++, t += delta )
    Ell[i].Def( LightRed, 200, P2d( 0, t ), F1, F2, ELLIPSE );
  X.Def( E * 0.11973, 0.05, -E + 0.0001, E - 0.0001, HARMONIC );
  Y.Def( E * 1.22495, 0.05, 0.05, 10, LINEAR );

  AllowRestart( );
}

void Scene::Draw( )
{
  int i;
  // The hyperbolas and the outer ellipses run out of the window as the families go on without
  // bound; the ellipses the window holds whole (semi-minor axis below its half height 12), the
  // animated pair's ellipse, their four common points and the foci are what the picture is about.
  for ( i = 0; i < ConicNum; i++ )
  {
    Essential( Ell[i].DistMC( ) < 12 );
    Ell[i].Draw( THIN );
    Essential( false );
    Hyp[i].Draw( THIN, 15 );
  }
  Yaxis2d.Draw( LightGreen, -15, 15, THIN );
  Xaxis2d.Draw( LightGreen, -15, -E, THIN );
  Xaxis2d.Draw( LightGreen, E, 15, THIN );
  Xaxis2d.Draw( LightRed, -E, E, THIN );

  RedConic.Def( Red, 150, P2d( 0, Y.Next( ) ), F1, F2, ELLIPSE );
  Real x0 = X.Next( );
  if ( fabs( x0 ) < 1e-6 )  // the hyperbola would degenerate into the y-axis
    x0 = 1e-6;
  GreenConic.Def( Green, 150, P2d( x0, 0 ), F1, F2, HYPERBOLA );

  Essential( true );
  RedConic.Draw( THICK );
  Essential( false );
  GreenConic.Draw( THICK, 15 );
  Essential( true );

  const Real x = RedConic.DistMA( ) * GreenConic.DistMA( ) / E;
  const Real y = RedConic.DistMC( ) * GreenConic.DistMC( ) / E;
  P2d( x, y ).Mark( Black, 0.2, 0.1 );
  P2d( x, -y ).Mark( Black, 0.2, 0.1 );
  P2d( -x, y ).Mark( Black, 0.2, 0.1 );
  P2d( -x, -y ).Mark( Black, 0.2, 0.1 );
  F1.Mark( Black, 0.15 );
  F2.Mark( Black, 0.15 );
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
    xyCoordinates( -16.0, 16.0, -12.0, 12.0 );
  }
}
