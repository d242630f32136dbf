#include "og/app/scene_template.h"

namespace og {

namespace {

constexpr const char* k2d = R"(// @NAME@: a new 2D scene. Render it with `og run @NAME@.cpp --render`.
#include "opengeom.h"

P2d A, B;
Circ2d Circle;

void Scene::Init( )
{
  A( -4, 0 );
  B( 4, 0 );
  Circle.Def( Blue, A, 3 );
  AllowRestart( );
}

void Scene::Draw( )
{
  Circle.Draw( THICK );
  StraightLine2d( Black, A, B, MEDIUM );
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  PrintString( Black, -10, 8, "frame %d", FrameNum( ) );
}

void Scene::Animate( )
{
  B.Rotate( A, 2 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -10.0, 10.0 );
  }
}
)";

constexpr const char* k3d = R"(// @NAME@: a new 3D scene. Render it with `og run @NAME@.cpp --render`.
#include "opengeom.h"

void Scene::Init( )
{
  AllowRestart( );
}

void Scene::Draw( )
{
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
    DefaultCamera( 28, 18, 12 );
  }
}
)";


constexpr const char* kKoch = R"(// @NAME@: a Koch-type fractal, one new teragon a frame. Render it with `og run @NAME@.cpp --render`.
// Change the motif to make your own fractal: every segment of the teragon, taken from (0, 0) to
// (1, 0), is replaced by the motif's polyline, turned and scaled onto the segment.
#include "opengeom.h"

const int MotifSize = 5;
const P2d Motif[MotifSize] = { P2d( 0, 0 ), P2d( 1.0 / 3, 0 ), P2d( 0.5, sqrt( 3.0 ) / 6 ),
                               P2d( 2.0 / 3, 0 ), P2d( 1, 0 ) };

class MyFractal: public KochFractal
{
public:
  virtual void Generator( void )
  {
    const int segments = Size( ) - 1;
    const int new_size = segments * ( MotifSize - 1 ) + 1;
    P2d *Q = new P2d [Size( )];
    for ( int i = 0; i < Size( ); i++ )
      Q[i] = GetPoint( i );
    O2d::Def( NoColor, new_size );
    for ( int i = 0, j = 0; i < segments; i++ )
    {
      V2d u( Q[i], Q[i+1] );           // the segment's direction and length
      V2d v( -u.y, u.x );              // u turned by 90 degrees
      for ( int m = 0; m < MotifSize - 1; m++, j++ )
        pPoints[j] = Q[i] + Motif[m].x * u + Motif[m].y * v;
    }
    pPoints[new_size-1] = Q[segments];
    IncreaseStep( );
    delete [] Q;
  }
};
MyFractal Fractal;

void Scene::Init( )
{
  P2d P[2];
  P[0]( -10, -3 );
  P[1]( 10, -3 );
  Fractal.Def( 2, P );
  AllowRestart( );
}

void Scene::Draw( )
{
  Fractal.Draw( Red, THIN );
  PrintString( Black, -11, 8, "step %d: %d points", Fractal.GetStep( ), Fractal.Size( ) );
}

void Scene::Animate( )
{
  if ( Fractal.Size( ) < 1000000 )  // the next teragon has MotifSize - 1 times as many segments
    Fractal.Generator( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -12.0, 12.0, -10.0, 10.0 );
  }
}
)";

constexpr const char* kLSystem = R"(// @NAME@: a plant grown by an L-system, one generation a frame. Render it with
// `og run @NAME@.cpp --render`. F draws a step, f moves, + and - turn by the angle, [ and ] save and
// restore the turtle; X only steers the growth. Change the atom, the angle and the rules.
#include "opengeom.h"

Canvas Cv( 640, 480 );
LSystem Plant( "X", 25 );
RandNum Rnd;

void Scene::Init( )
{
  Plant.AddRule( 'X', "F+[[X]-X]-F[-FX]+X" );
  Plant.AddRule( 'F', "FF" );
  Rnd.Def( -1, 1 );
  AllowRestart( );
}

void Scene::Draw( )
{
  const int generation = ( FrameNum( ) - 1 ) % 7;
  SetRandomSeed( RandomSeed( ) );  // the same random plant in every frame
  Cv.setWindow( -45, 45, -2, 65.5 );  // the viewport's aspect 4:3
  Cv.setViewport( 0, 640, 0, 480 );
  Cv.moveTo( 0, 0 );
  Cv.turnTo( 80 );
  TurtleOptions options;
  options.step = 20 * pow( 0.5, generation );  // F -> FF: halve the step to keep the size
  options.angle_jitter = 5;                      // degrees of random variation a turn
  options.width = 4;
  options.taper = 0.75;                          // thinner after each branching
  Cv.setColor( DarkGreen );
  Plant.Draw( Cv, generation, options, &Rnd );
  PrintString( Black, 10, 460, "generation %d: %d symbols", generation, (int) Plant.Produce( generation ).size( ) );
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
    xyCoordinates( 0, 640, 0, 480 );
}
)";

}  // namespace

std::string SceneTemplate(const std::string& name, SceneKind kind) {
  std::string text;
  switch (kind) {
    case SceneKind::k2d: text = k2d; break;
    case SceneKind::k3d: text = k3d; break;
    case SceneKind::kKoch: text = kKoch; break;
    case SceneKind::kLSystem: text = kLSystem; break;
  }
  for (std::size_t at = text.find("@NAME@"); at != std::string::npos; at = text.find("@NAME@", at))
    text.replace(at, 6, name);
  return text;
}

}  // namespace og
