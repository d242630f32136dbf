// lofting: a vase skinned through six section curves. The sections are NURBS ellipses of
// different sizes, turned against each other, one of them with extra knots; the loft gives them
// one knot vector by knot insertion and interpolates their control points across, so that the
// surface passes through every section exactly (spline surfaces, end of chapter 3).
#include "opengeom.h"

const int N = 6;
NURBS3d Section[N];
NURBS_Surf Vase;

void Scene::Init( )
{
  const Real a[N] = { 2.2, 3.2, 2.0, 1.1, 1.6, 2.4 };
  const Real b[N] = { 1.5, 2.0, 1.2, 0.75, 1.0, 1.4 };
  const Real z[N] = { -6, -3.5, 0, 3, 5, 6.5 };
  const Real s = sqrt( 0.5 );
  const Real x[9] = { 1, 1, 0, -1, -1, -1, 0, 1, 1 }, y[9] = { 0, 1, 1, 1, 0, -1, -1, -1, 0 };
  const Real W[9] = { 1, s, 1, s, 1, s, 1, s, 1 };
  const Real K[12] = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
  for ( int k = 0; k < N; k++ )
  {
    P3d P[9];
    const Real turn = 0.3 * k;  // radians
    for ( int i = 0; i < 9; i++ )
    {
      const Real u = a[k] * x[i], v = b[k] * y[i];
      P[i]( u * cos( turn ) - v * sin( turn ), u * sin( turn ) + v * cos( turn ), z[k] );
    }
    Section[k].Def( Red, 100, 12, K, 9, P, W );
  }
  Section[2].InsertKnot( 0.1 );
  Section[2].InsertKnot( 0.6 );
  std::vector<NURBS3d> sections( Section, Section + N );
  Vase.DefLoft( Orange, 61, 81, sections, 2 );
}

void Scene::Draw( )
{
  Vase.Shade( SMOOTH, REFLECTING );
  Vase.Contour( Black, MEDIUM );
  // The sections are the parameter lines u = u_k of the loft.
  for ( int k = 0; k < N; k++ )
    Vase.ULine( Red, Vase.GetInterpolationParameterU( k ), VERY_THICK );
  PrintString( Black, -13, 9, "loft through %d NURBS sections: %d x %d control points", N, Vase.GetPointNumU( ),
               Vase.GetPointNumV( ) );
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
    DefaultCamera( 24, 16, 14 );
}
