// circumference3d: the theorem of the angle at the circumference on a circle in space
// (handbook 1.4, "The third dimension — quite easy").
#include "opengeom.h"

P3d A, B, C, M;
Circ3d CircumCircle;

void Scene::Init( )
{
  A( -4, 3, -3 ); // points of a triangle
  B( 4, 0, 3 );
  C( 3, 0, 5 );
  CircumCircle.Def( Black, A, B, C, 100 );
  M = CircumCircle.GetCenter( ); // center of circle
  HiQuality( ); // output allows Greek letters
  AllowRestart( ); // restart via menu is possible
}

void Scene::Draw( )
{
  StraightLine3d( Black, A, B, VERY_THICK );
  StraightLine3d( Green, A, C, MEDIUM );
  StraightLine3d( Green, B, C, MEDIUM );
  CircumCircle.Draw( THIN );
  Real gamma;
  // show the angle gamma as an arc
  gamma = fabs( MarkAngle( Blue, A, C, B, 1, 20, THIN ) );
  // show the value of the angle on the screen
  // (in the upper left corner: the handbook's ( -3, 8 ) lies on the circle, now that it fills the picture)
  PrintString( Blue, -12.5, 8.5, "$gamma$=%.3f", gamma );
  PrintString( Blue, -12.5, 7.5, "180 -$gamma$=%.3f", 180 - gamma );
  // mark the points
  A.Mark( Red, 0.2, 0.1 );
  B.Mark( Red, 0.2, 0.1 );
  C.Mark( Green, 0.2, 0.1 );
  M.Mark( Gray, 0.15, 0.1 );
}

void Scene::Animate( )
{
  C.Rotate( CircumCircle.GetAxis( ), 1 ); // C runs on the circle
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) ) // Initialization of the drawing window
  {
    DefaultOrthoProj( 28, 18, 12 );
    ChangeTarget( M.x, M.y, M.z );  // the circle in the middle of the picture, and larger
    ZoomIn( 1.5 );
  }
}
