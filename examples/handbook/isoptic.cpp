// isoptic: the points from which an ellipse is seen under a given angle ω (and 180° − ω), by the
// construction with the circle over the major axis (handbook 2.7, Example 2.40, Figure 2.63): two
// lines through F2 at the angle ω meet the circle d in 1, 1' and 2, 2'; the normals of the lines
// there are tangents of the ellipse (d is its pedal curve for F2), and the vertices of the
// parallelogram of these four tangents lie on the isoptics of ω and 180° − ω.
#include "opengeom.h"

const Real A = 6, B = 4;
const P2d F1( -sqrt( A * A - B * B ), 0 ), F2( sqrt( A * A - B * B ), 0 );
Circ2d Circle;    // radius A about the centre: the pedal curve of the ellipse for a focus
Conic Ellipse;
PulsingReal OmegaPulse;
Real Omega;
Real U;  // the direction of the first line of the construction

// The tangent of the ellipse through the circle point X: perpendicular to F2 X in X.
template <bool First>
class Isoptic: public ParamCurve2d
{
public:
  P2d CurvePoint( Real u )
  {
    StrL2d s1, s2;
    s1.Def( F2, V2d( cos( u ), sin( u ) ) );
    s2 = s1;
    s2.Rotate( F2, Omega );
    P2d X1, X2;
    Circle.SectionWithStraightLine( s1, X1, X2 );
    if ( ( s1.GetParameter( X1 ) > 0 ) == First )
      s1.Rotate( X1, 90 );
    else
      s1.Rotate( X2, 90 );
    Circle.SectionWithStraightLine( s2, X1, X2 );
    if ( s2.GetParameter( X1 ) > 0 )
      s2.Rotate( X1, 90 );
    else
      s2.Rotate( X2, 90 );
    return s1 * s2;
  }
};
Isoptic<true> Isoptic1;   // seen under 180° − ω
Isoptic<false> Isoptic2;  // seen under ω

void Scene::Init( )
{
  Circle.Def( LightGray, Origin2d, A );
  Ellipse.Def( Black, 100, Origin2d, P2d( A, 0 ), P2d( 0, B ) );
  // from 60° to 120°: further out, the isoptic of ω leaves any sensible picture
  OmegaPulse.Def( 70, 0.15, 60, 120, HARMONIC );
  Omega = OmegaPulse( );
  U = 1.0;
  AllowRestart( );
}

void Scene::Draw( )
{
  Circle.Draw( THIN );
  Ellipse.Draw( THICK );
  Isoptic1.Def( Red, 200, 0, 2 * PI );
  Isoptic2.Def( Blue, 200, 0, 2 * PI );
  Isoptic1.Draw( MEDIUM, 5 );
  Isoptic2.Draw( MEDIUM, 5 );
  // the construction for the lines through F2 in the directions U and U + ω
  StrL2d s[2];
  s[0].Def( F2, V2d( cos( U ), sin( U ) ) );
  s[1] = s[0];
  s[1].Rotate( F2, Omega );
  P2d X[2][2];     // X[k][0] on the positive half-ray of s[k] (the points 1, 2), X[k][1] on the other (1', 2')
  StrL2d t[2][2];  // the tangents there
  const char *name[2][2] = { { "1", "1'" }, { "2", "2'" } };
  for ( int k = 0; k < 2; k++ )
  {
    Circle.SectionWithStraightLine( s[k], X[k][0], X[k][1] );
    if ( s[k].GetParameter( X[k][0] ) < 0 )
    {
      P2d tmp;
      SwapElements( X[k][0], X[k][1], tmp );
    }
    s[k].Draw( Gray, s[k].GetParameter( X[k][1] ) - 1, s[k].GetParameter( X[k][0] ) + 1, THIN );
    for ( int j = 0; j < 2; j++ )
      t[k][j].Def( X[k][j], s[k].GetNormalVector( ) );
  }
  MarkAngle( Gray, X[0][0], F2, X[1][0], 1.2, 20, THIN );
  // the parallelogram: (1, 2) and (1', 2') on the isoptic of 180° − ω, (1', 2) and (1, 2') on that of ω
  P2d V[2][2];
  for ( int i = 0; i < 2; i++ )
    for ( int j = 0; j < 2; j++ )
      V[i][j] = t[0][i] * t[1][j];
  for ( int k = 0; k < 2; k++ )
    for ( int j = 0; j < 2; j++ )
    {
      // each tangent from its point on d over the two vertices on it
      const P2d &P = k == 0 ? V[j][0] : V[0][j], &Q = k == 0 ? V[j][1] : V[1][j];
      Real u[3] = { 0, t[k][j].GetParameter( P ), t[k][j].GetParameter( Q ) };
      t[k][j].Draw( Green, fmin( u[0], fmin( u[1], u[2] ) ) - 1, fmax( u[0], fmax( u[1], u[2] ) ) + 1, THIN );
      X[k][j].Mark( Black, 0.12 );
      X[k][j].AttachString( Black, 0.25, 0.2, name[k][j] );
    }
  for ( int i = 0; i < 2; i++ )
    for ( int j = 0; j < 2; j++ )
      V[i][j].Mark( i == j ? Red : Blue, 0.2, 0.1 );
  F1.Mark( Black, 0.12 );
  F2.Mark( Black, 0.12 );
  PrintString( Black, -11, 9, "$omega$ = %.1f", Omega );
}

void Scene::Animate( )
{
  Omega = OmegaPulse.Next( );
  U += Arc( 0.6 );
}

void Scene::CleanUp( )
{
}

void Projection::Def( )
{
  if ( VeryFirstTime( ) )
  {
    xyCoordinates( -16.0, 16.0, -12.0, 12.0 );
  }
}
