// nurbs_surf: a torus as a NURBS surface — the NURBS circle turned about the axis, 9 × 9 control
// points whose weights are products of 1 and √2/2. With these weights it is the exact torus;
// here the weights of the net's "corner" points (odd rows and columns) swing from 0.2 to 2: the
// torus turns into a pillow-like ring and into a squarish one, always through the same
// points of the net's even rows and columns (spline surfaces, end of chapter 3).
#include "opengeom.h"

NURBS_Surf Torus;
PulsingReal Weight;
const Real R = 6, r = 2;

void SetWeights( Real w )
{
  for ( int i = 0; i < Torus.GetPointNumU( ); i++ )
    for ( int j = 0; j < Torus.GetPointNumV( ); j++ )
      Torus.SetWeight( i, j, ( i % 2 ? w : 1 ) * ( j % 2 ? w : 1 ) );
}

void Scene::Init( )
{
  Torus.DefTorus( Yellow, 73, 37, Origin, R, r );
  Weight.Def( sqrt( 0.5 ), 0.02, 0.2, 2, HARMONIC );
  AllowRestart( );
}

void Scene::Draw( )
{
  Torus.Shade( SMOOTH, REFLECTING );
  Torus.Contour( Black, MEDIUM );
  Torus.DrawControlNet( Blue, THIN );
  Torus.MarkControlPoints( Blue, 0.15, 0.1 );
  PrintString( Black, -13, 9, "NURBS torus: 9 x 9 control points, weight of the corner points %.3f", Weight( ) );
  if ( fabs( Weight( ) - sqrt( 0.5 ) ) < 0.006 )
    PrintString( Red, -13, 8, "= sqrt(2)/2: the exact torus" );
}

void Scene::Animate( )
{
  SetWeights( Weight.Next( ) );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
    DefaultCamera( 24, 30, 27 );
}
