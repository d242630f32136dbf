// manipulate_camera4: the top view of the dodecahedron by moving the camera, not the object —
// the better way for one object (handbook 3.2; compare manipulate_camera3).
#include "opengeom.h"
#include "dodecahedron.h"

RegDodecahedron D;

void Scene::Init( )
{
  D.Def( Green, 4 );
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 0, 0, 35 ); // Top view
  }
}

void Scene::Draw( )
{
  D.ShadeWithContour( Black, MEDIUM );
}

void Scene::Animate( )
{
}

void Scene::CleanUp( )
{
}
