// pohlke: Pohlke's theorem — three segments from one point, not all on a line, are always the
// parallel projection of three equal and mutually orthogonal segments, scaled. Here the axis
// images O X, O Y, O Z are given (Z wanders), the picture of a house and its unit cube follows
// with its hidden edges dashed, and the projection Pohlke promises is found: the angle of its rays
// with the image plane (90° for an orthogonal axonometry, where Gauss's sum of squares vanishes)
// and its scale (handbook 5.1, descriptive geometry).
#include "opengeom.h"

Axonometry Axo;
Real Phi;

void Scene::Init( )
{
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  const P2d O( 1, -3 );
  const P2d X = O + V2d( -1.3, -0.95 ), Y = O + V2d( 1.8, -0.55 );
  const P2d Z = O + V2d( 0.4 * sin( Arc( Phi ) ), 1.7 + 0.25 * cos( Arc( 2 * Phi ) ) );
  Axo.Def( O, X, Y, Z );

  // the house of the other scenes, 2 units to the axes' unit
  std::vector<P3d> v = {
    P3d( 0, 0, 0 ), P3d( 3, 0, 0 ), P3d( 3, 2, 0 ), P3d( 0, 2, 0 ),
    P3d( 0, 0, 1.6 ), P3d( 3, 0, 1.6 ), P3d( 3, 2, 1.6 ), P3d( 0, 2, 1.6 ),
    P3d( 0, 1, 2.6 ), P3d( 3, 1, 2.6 ) };
  std::vector<O3d::Face> f = {
    { 3, 2, 1, 0 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 9, 5 }, { 3, 0, 4, 8, 7 }, { 4, 5, 9, 8 }, { 6, 7, 8, 9 } };
  Polyhedron house;
  house.Def( Gray, v, f );
  house.Translate( 0.5, 0.5, 0 );
  V3d d, r, u;
  Axo.View( d, r, u );
  HiddenLines hidden;
  hidden.Add( house, Black, THICK );
  hidden.Compute( d, r, u );
  hidden.Draw( [&]( const P3d &p ) { return Axo.Image( p ); }, HIDDEN_DASHED, MEDIUM );

  // the axes and their unit points
  DrawArrow2d( Red, O, O + 5 * ( X - O ), 1, 0.35, FILLED, MEDIUM );
  DrawArrow2d( DarkGreen, O, O + 5 * ( Y - O ), 1, 0.35, FILLED, MEDIUM );
  DrawArrow2d( Blue, O, O + 5 * ( Z - O ), 1, 0.35, FILLED, MEDIUM );
  X.Mark( Red, 0.2, 0.1 );
  Y.Mark( DarkGreen, 0.2, 0.1 );
  Z.Mark( Blue, 0.2, 0.1 );
  O.Mark( Black, 0.2, 0.1 );
  X.AttachString( Red, -0.9, -0.6, "X" );
  Y.AttachString( DarkGreen, 0.3, -0.7, "Y" );
  Z.AttachString( Blue, -0.8, 0.2, "Z" );
  O.AttachString( Black, -0.8, 0.3, "O" );

  PrintString( Black, -14, 9.5, "Pohlke: the picture is a parallel projection" );
  PrintString( Black, -14, 8.2, "rays at %.2f deg to the image plane, scale %.3f", Axo.RayAngle( ), Axo.Scale( ) );
  PrintString( Axo.IsOrthogonal( 1e-3 ) ? DarkGreen : Gray, -14, 6.9, "Gauss: |OX² + OY² + OZ²| / (|OX|² + |OY|² + |OZ|²) = %.4f%s",
               Axo.GaussDefect( ), Axo.IsOrthogonal( 1e-3 ) ? "  (orthogonal)" : "" );
  const V3d s = Axo.ProjectionDirection( );
  PrintString( Gray, -14, 5.6, "ray direction (%.3f, %.3f, %.3f)", s.x, s.y, s.z );
}

void Scene::Animate( )
{
  Phi += 1;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -15.0, 15.0, -11.0, 11.0 );
  }
}
