// manipulate_camera3: a top view made by rotating the object — a dodecahedron turned by a
// matrix so that its z-direction points to the eye; its coordinates really change (handbook 3.2).
// Compare manipulate_camera4, which moves the camera instead.
#include "opengeom.h"
#include "dodecahedron.h"

RegDodecahedron D;
Boolean Rotated = false;

void Scene::Init( )
{
  D.Def( Green, 4 );
  Rotated = false;
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultOrthoProj( 28, 18, 12 );
    // The handbook turns D in Init; here Init runs before the camera exists, so it is done once
    // the camera is known.
    if ( !Rotated )
    {
      RotMatrix r;
      r.Def( TheCamera.GetPosition( ) );
      D.MatrixMult( r );
      Rotated = true;
    }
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
