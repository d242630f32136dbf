// dragon_filling_curve: the Koch curve that fills the Dragon — each new point alternately to the
// right and to the left of its segment (handbook 2.4, Example 2.26, Figure 2.38).
#include "opengeom.h"

class DragonCurve: public KochFractal
{
public:
  virtual void Generator( void )
  {
    int n = 1;
    int n1 = n + 1;
    int size1 = Size( ) - 1;
    int new_size = size1 * n + Size( );
    int i, j;
    P2d *Q = new P2d [Size( )];
    for ( i = 0; i < Size( ); i++ )
      Q[i] = GetPoint( i );
    O2d::Def( NoColor, new_size );
    for ( i = 0, j = 0; i < size1; i++, j += n1 )
    {
      pPoints[j] = Q[i];
      V2d v( Q[i], Q[i+1] );
      v /= 2;
      V2d w( v.y, -v.x );
      if ( i % 2 )
        w *= -1;
      pPoints[j+1] = pPoints[j] + v + w;
    }
    pPoints[new_size-1] = Q[size1];
    IncreaseStep( );
    delete [] Q;
  }
};
DragonCurve Dragon;

void Scene::Init( )
{
  P2d P[2];
  P[0]( -6, -2 );
  P[1]( 6, -2 );
  Dragon.Def( 2, P );
}

void Scene::Draw( )
{
  Silent( );
  Dragon.Draw( Red, THIN );
  PrintString( Black, -10.2, 3.0, "step %d: %d points", Dragon.GetStep( ), Dragon.Size( ) );
}

void Scene::Animate( )
{
  if ( Dragon.GetStep( ) < 18 )
    Dragon.Generator( );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    // The Dragon over the initiator ( -6, -2 ) ( 6, -2 ) spans x from -10.1 to 8 and y from
    // -10.1 to 2.2: the window holds it whole and shows the initiator of the first frame (and
    // the angle of the second) as large as that allows.
    xyCoordinates( -10.6, 8.6, -10.8, 3.6 );
  }
}
