// rolling_snail: an equiangular spiral rolls up and down a stair. Each tread is as long as the
// spiral arc from φ = 0 to 2π, and the risers lean by the constant angle between radius vector and
// tangent, so the spiral fits into each corner and rolls on without slipping (handbook 2.2,
// Example 2.17, Figures 2.18–2.20).
#include "opengeom.h"

const Real P = 0.3;          // the spiral's parameter: risers of about 0.29 of a tread
const Real Length = 7;       // the length of a tread
const int N = 3;             // treads
P2d Vertex[2 * N];           // tread i runs from Vertex[2i] to Vertex[2i + 1]
P2d Floor;                   // the foot of the first riser, on the floor in front of the stair
EquiangularSpiral Spiral;
Real T, Delta;               // distance of the point of contact from the tread's start; its step
int Index;                   // first vertex of the present tread

// Draws the spiral arc and the radius segment S E of the wheel in the position where it has rolled
// the arc of length dist and touches the line through V with direction v at V (the handbook's RotateAndDraw, with the motion computed by
// EquiangularSpiral::RollingMotion instead of undoing a rotation).
void RotateAndDraw( ThinOrThick thickness, Real dist, P2d V, V2d v )
{
  Motion2d m = Spiral.RollingMotion( dist, V, v );
  L2d wheel;
  wheel.Def( Black, 0 );
  const int n = 200;
  for ( int i = 0; i <= n; i++ )
    wheel.AddPoint( m.Apply( Spiral.CurvePoint( 2 * PI * i / n ) ) );
  wheel.Draw( thickness );
  const P2d S = m.Apply( Spiral.CurvePoint( 0 ) ), E = m.Apply( Spiral.CurvePoint( 2 * PI ) );
  StraightLine2d( Black, S, E, thickness );
  m.Apply( Origin2d ).Mark( Red, 0.2, 0.1 );
  m.Apply( Spiral.CurvePoint( Spiral.ParamValue( 0, dist ) ) ).Mark( Blue, 0.12 );
}

void Scene::Init( )
{
  // radius of the spiral from the arc length of one turn:
  // Length = r √(1 + P²) / P · (e^(2πP) − 1)
  Real r = fabs( Length * P / Sqrt( 1 + P * P ) / ( exp( 2 * PI * P ) - 1 ) );
  Spiral.Def( Black, 150, r, P, 0, 2 * PI );
  Real angle = atan( P );              // 90° minus the angle of radius vector and tangent
  Real h = r * fabs( exp( 2 * PI * P ) - 1 );  // the segment S E
  Real height = h * cos( angle );
  int i;
  for ( i = 0; i < N; i++ )
  {
    // the riser goes up by h cos(angle) and back by h sin(angle): the little corner
    Vertex[2 * i].Def( -9.5 + i * ( Length - h * sin( angle ) ), -2 + i * height );
    Vertex[2 * i + 1] = Vertex[2 * i] + Length * Xdir2d;
  }
  Floor = Vertex[0] + V2d( h * sin( angle ), -height );
  T = 0;
  Delta = 0.07;
  Index = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  // the stair: treads, leaning risers, and a wall below
  Poly2d stair;
  stair.Def( LightYellow, 2 * N + 3, FILLED );
  stair[1] = Floor;
  for ( int i = 0; i < 2 * N; i++ )
    stair[i + 2] = Vertex[i];
  stair[2 * N + 2]( Vertex[2 * N - 1].x, Floor.y - 0.6 );
  stair[2 * N + 3]( Floor.x, Floor.y - 0.6 );
  stair.Shade( );
  StraightLine2d( DarkGray, Floor - 1.5 * Xdir2d, Floor, THICK );
  StraightLine2d( DarkGray, Floor, Vertex[0], THICK );
  for ( int i = 0; i + 1 < 2 * N; i++ )
    StraightLine2d( DarkGray, Vertex[i], Vertex[i + 1], THICK );
  Spiral.Def( Black, 150, Spiral.Radius( ), P, 0, 2 * PI );
  RotateAndDraw( THICK, T, Vertex[Index] + T * Xdir2d, Xdir2d );
}

void Scene::Animate( )
{
  T += Delta;
  if ( T > Length )
  {
    T = 0;
    Index += 2;
    if ( Index == 2 * N )
    {
      Index -= 2;
      Delta *= -1;
      T = Length;
    }
  }
  if ( T < 0 )
  {
    T = Length;
    Index -= 2;
    if ( Index == -2 )
    {
      Index = 0;
      Delta *= -1;
      T = 0;
    }
  }
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // the stair from the floor line to the last tread, and room for the snail above it
    const Real top = Vertex[2 * N - 1].y + 2 * Spiral.Radius( ) * exp( 2 * PI * P );
    xyCoordinates( Floor.x - 2.0, Vertex[2 * N - 1].x + 0.5, Floor.y - 1.0, top + 0.5 );
  }
}
