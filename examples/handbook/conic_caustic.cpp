// conic_caustic: caustics of first, second, ... order of rays from a pole E reflected again and
// again in a conic (handbook 2.5, Example 2.32, Figure 2.45): frames 1 to 4 the caustics of an
// ellipse up to order 1, 2, 3, 4 (left of the figure), frames 5 to 7 those of a circle up to order
// 1, 2, 3 with E at infinity, i.e. parallel rays (right of the figure; order 1 is the nephroid).
#include "opengeom.h"

Real A = 6, B = 4;               // the conic's semi-axes (A = B: the circle)
const TypeOfConic Type = ELLIPSE;
const P2d E( -2, 1 );            // the pole ...
Boolean EAtInfinity = false;     // ... or, at infinity, the direction Dir of the rays
const V2d Dir( 1, 0 );
const int N = 4;                 // orders of the ellipse's caustics
const int NCircle = 3;           // orders of the circle's caustics
const Boolean DrawAll = true;    // all orders up to the current one in one picture
Conic ReflConic;
Color Col[9] = { Red, Blue, Green, Magenta, Orange, Cyan, Brown, Pink, Gray };

P2d ConicPoint( Real t )
{
  if ( Type == ELLIPSE )
    return P2d( A * cos( t ), B * sin( t ) );
  if ( Type == HYPERBOLA )
    return P2d( A / cos( t ), B * tan( t ) );
  else // parabola
  {
    const Real factor = -B - B * sin( t );
    return P2d( A * B * cos( t ) / factor, 2 * B * B * sin( t ) / factor );
  }
}

StrL2d ReflectLine( P2d E, int n, Real t )
{
  P2d C = ConicPoint( t );
  StrL2d s;
  if ( EAtInfinity )
    s.Def( C, Dir );
  else
    s.Def( C, E );
  StrL2d c = ReflConic.GetPolar( C );
  s.Reflect( c );
  int i;
  P2d S1, S2;
  for ( i = 1; i < n; i++ )
  {
    ReflConic.SectionWithStraightLine( s, S1, S2 );
    if ( S2.Distance( C ) < S1.Distance( C ) )  // leave C along s to the conic's other point
      S2 = S1;
    if ( S2.Distance( C ) < 1e-9 * A )  // a grazing ray touches the conic at C only: it leaves along the tangent
      break;
    s.Def( C, S2 );
    c = ReflConic.GetPolar( S2 );
    s.Reflect( c );
    C = S2;
  }
  return s;
}

class MyCaustic: public ClassCurve2d
{
public:
  StrL2d Tangent( Real t )
  {
    return ReflectLine( E, refl_numb, t );
  }
  int refl_numb;
  void Def( Color c, int m, Real umin, Real umax, int n )
  {
    refl_numb = n;
    ClassCurve2d::Def( c, m, umin, umax );
  }
};
MyCaustic Caustic[N + 1];

// The reflecting conic: the ellipse A, B or the circle of radius A.
void DefineConic( Real a, Real b )
{
  A = a, B = b;
  P2d P[5];
  for ( int i = 0; i < 5; i++ )
    P[i] = ConicPoint( i );
  ReflConic.Def( Black, 100, P );
}

void Scene::Init( )
{
  DefineConic( 6, 4 );
  EAtInfinity = false;
}

void Scene::Draw( )
{
  const int frame = ( FrameNum( ) - 1 ) % ( N + NCircle );
  const Boolean circle = frame >= N;
  if ( circle != EAtInfinity )
  {
    EAtInfinity = circle;
    if ( circle )
      DefineConic( 5, 5 );
    else
      DefineConic( 6, 4 );
  }
  const int k = circle ? frame - N + 1 : frame + 1;
  // The caustics of the circle in parallel light lie inside it (a ray reflected n times keeps its
  // distance from the centre); those of the ellipse from a pole that is no focus run off to
  // infinity where neighbouring reflected rays are parallel, and leave the picture.
  for ( int i = DrawAll ? 1 : k; i <= k; i++ )
  {
    Caustic[i].Def( Col[i % 9], i * 200, -PI, PI, i );
    Essential( circle );
    Caustic[i].Draw( THIN, 20 );
    Essential( false );
  }
  Xaxis2d.Draw( Gray, -10, 10, THIN );
  Yaxis2d.Draw( Gray, -7, 7, THIN );
  Essential( true );  // the reflecting conic and the pole, or the rays from the pole at infinity
  ReflConic.Draw( THICK );
  if ( EAtInfinity )
  {
    // the parallel rays coming in from E at infinity
    for ( int j = -2; j <= 2; j++ )
      DrawArrow2d( Black, P2d( -11, 1.6 * j ), P2d( -8, 1.6 * j ), 1, 0.35, FILLED, THIN );
    PrintString( Black, -11, 7.4, "caustics up to order %d of a circle, E at infinity", k );
  }
  else
  {
    E.Mark( Red, 0.2, 0.1 );
    E.AttachString( Red, 0.3, 0.3, "E" );
    PrintString( Black, -11, 7.4, "caustics up to order %d of an ellipse", k );
  }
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
    xyCoordinates( -12.0, 12.0, -8.0, 8.0 );
  }
}
