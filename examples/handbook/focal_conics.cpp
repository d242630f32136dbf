// focal_conics: two pairs of focal conics — an ellipse and a hyperbola, two parabolas — in
// orthogonal planes, the vertices of each the foci of the other (handbook 2.5, Example 2.33, Figure 2.46).
#include "opengeom.h"

Conic3d FocalConic1, FocalConic2, FocalParabola1, FocalParabola2;
P3d E1, E2, F1, F2, P1, P2;

void Scene::Init( )
{
  P3d P;
  P.Def( 0, -4, 0 );
  E1.Def( 4, -9, 0 );
  E2.Def( -4, -9, 0 );
  FocalConic1.Def( Red, 100, P, E1, E2, ELLIPSE );
  F1 = FocalConic1.GetA( );
  F2 = FocalConic1.GetB( );
  V3d v = FocalConic1.GetC( ) - FocalConic1.GetM( );
  P = F1 + 2 * FocalConic1.DistMC( ) / E1.Distance( E2 ) * v;
  P.Rotate( StrL3d( E1, E2 ), 90 );
  TypeOfConic type2 = ( FocalConic1.type( ) == ELLIPSE ) ? HYPERBOLA : ELLIPSE;
  FocalConic2.Def( Green, 100, P, F1, F2, type2 );

  P1.Def( -2, 4, 0 );
  P2.Def( 2, 4, 0 );
  P3d Q[5];
  Q[0] = P2;
  Real dist = P1.Distance( P2 );
  V3d w;
  w.Def( 0, 0, 1 );
  Q[1] = P1 + 2 * dist * w;
  Q[2] = P1 - 2 * dist * w;
  v = 0.5 * ( P2 - P1 );
  dist *= sqrt( 2 );  // so that the five points lie on the parabola with focus P1 and vertex P2
  Q[3] = P1 + v + dist * w;
  Q[4] = P1 + v - dist * w;
  FocalParabola1.Def( Blue, 100, Q );
  Plane p;
  p.Def( 0.5 * ( P1 + P2 ), V3d( P1, P2 ) );  // the plane of symmetry of P1 P2
  int i;
  for ( i = 0; i < 5; i++ )
    Q[i].Reflect( p );
  FocalParabola2.Def( Yellow, 100, Q );
}

void Scene::Draw( )
{
  FocalConic1.Draw( THICK );
  FocalConic2.Draw( THICK );
  FocalConic1.MajorAxis( ).Draw( Black, -10, 10, THIN );
  FocalConic1.MinorAxis( ).Draw( Black, -8, 8, THIN );
  FocalConic2.MinorAxis( ).Draw( Black, -15, 15, THIN );
  FocalParabola1.Draw( THICK );
  FocalParabola2.Draw( THICK );
  FocalParabola1.MajorAxis( ).Draw( Black, -10, 10, THIN );
  E1.Mark( Green, 0.2, 0.1 );
  E2.Mark( Green, 0.2, 0.1 );
  F1.Mark( Red, 0.2, 0.1 );
  F2.Mark( Red, 0.2, 0.1 );
  P1.Mark( Yellow, 0.2, 0.1 );
  P2.Mark( Blue, 0.2, 0.1 );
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
    // further out than the handbook's ( 35, −25, 20 ), aimed at the middle of the two pairs
    DefaultCamera( 56, -46, 32 );
    ChangeTarget( 1, -6.5, 0 );
  }
}
