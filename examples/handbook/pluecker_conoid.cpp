// pluecker_conoid: Plücker's conoid z = c sin 2φ, the ruled surface of the lines that meet the
// z-axis at right angles at the height c sin 2φ of their direction angle φ (handbook 3.2,
// Example 3.17 and Figure 3.6). Its two torsal generators (red), where the tangent plane does not
// turn along the generator, lie at the top and the bottom of the axis segment the surface covers;
// a generator runs round with its central point, which is on the axis.
#include "opengeom.h"
#include "ruled_surface.h"

PlueckerConoid Conoid;
Real Phi;

void Scene::Init( )
{
  Conoid.Def( Yellow, 3, 7, 2, 160, 24 );
  Phi = 0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Conoid.Shade( SMOOTH, REFLECTING );
  Conoid.Contour( Black, MEDIUM );
  for ( int i = 0; i < 24; i++ )
    Conoid.ULine( DarkGray, PI * i / 24, THIN );
  std::vector<Real> torsal = Conoid.TorsalGenerators( );
  for ( size_t i = 0; i < torsal.size( ); i++ )
    Conoid.DrawGenerator( Red, torsal[i], THICK );
  Zaxis.Draw( Black, -5, 5, THICK );
  Conoid.DrawGenerator( Blue, Phi, VERY_THICK );
  Conoid.CentralPoint( Phi ).Mark( Blue, 0.25, 0.12 );
}

void Scene::Animate( )
{
  Phi += PI / 180;
  if ( Phi > PI )
    Phi -= PI;
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    DefaultCamera( 26, 18, 14 );
    ParallelLight( 1, 2, 3 );
  }
}
