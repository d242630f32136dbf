#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include "og/geo3d/box.h"
#include "og/geo3d/cad3_data.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/geo3d/reg_frustum.h"
#include "og/solids/solid.h"
#include "../../src/solids/mesh_kernel.h"

namespace og {
double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
void Print(const char* what) {
  const auto& t = solids_detail::LastBooleanTimes();
  printf("%s: to_kernel %.3f fast %.3f check %.3f exact %.3f from %.3f used_exact %d kept %d\n", what, t.to_kernel, t.fast, t.check, t.exact, t.from_kernel, t.used_exact, t.kept_exact);
}
Solid BoxSolid(P3d a, P3d b) { Box x; x.Def(Gray, a, b); Solid s; s.Def(Gray, x); return s; }
void Fractal(std::vector<Solid>& holes, double w, double x, double y, int depth, int max) {
  w /= 3;
  holes.push_back(BoxSolid(P3d(x - w / 2, y - w / 2, -0.5), P3d(x + w / 2, y + w / 2, 0.5)));
  if (depth == max) return;
  const double off[8][2] = {{-w,-w},{-w,0},{-w,w},{0,w},{w,w},{w,0},{w,-w},{0,-w}};
  for (auto& o : off) Fractal(holes, w, x + o[0], y + o[1], depth + 1, max);
}
TEST(Scratch, Menger) {
  for (int depth = 2; depth <= 3; ++depth) {
    std::vector<Solid> holes;
    Fractal(holes, 1, 0, 0, 1, depth);
    Solid h;
    for (auto& s : holes) h += s;
    double t0 = Now();
    Solid m = BoxSolid(P3d(-0.5,-0.5,-0.5), P3d(0.5,0.5,0.5));
    m -= h; Print("z");
    Solid hx = h; hx.Rotate(Yaxis, 90); m -= hx; Print("x");
    Solid hy = h; hy.Rotate(Xaxis, 90); m -= hy; Print("y");
    double t1 = Now();
    std::string why;
    bool valid = m.IsValid(&why);
    printf("depth %d: %.3f s, genus %d, triangles %d, volume %.9f valid %d %s\n", depth, t1 - t0, m.Genus(), m.NumberOfTriangles(), m.Volume(), valid, why.c_str());
  }
}
TEST(Scratch, Spheres) {
  Sphere sp; sp.Def(Gray, Origin, 1);
  Solid a; a.Def(Gray, sp, MeshTolerance::Length(0.001));
  Solid b = a; b.Translate(0.5, 0.5, 0.5);
  printf("sphere triangles %d\n", a.NumberOfTriangles());
  for (int i = 0; i < 3; ++i) { double t0 = Now(); Solid d = a - b; printf("difference %.3f s, %d triangles\n", Now() - t0, d.NumberOfTriangles()); Print("d"); }
}
TEST(Scratch, Kardan) {
  Cad3Data k; k.ReadNewMember("kardan_complete.stl", 0.08);
  double t0 = Now();
  Solid s; s.Def(k);
  std::string why;
  printf("kardan %.3f s: %d triangles genus %d pieces %d volume %.4f valid %d %s\n", Now() - t0, s.NumberOfTriangles(), s.Genus(), s.NumberOfPieces(), s.Volume(), s.IsValid(&why), why.c_str());
}
}
namespace og {
TEST(Scratch, Reflect) {
  RegPrism p; p.Def(Gray, 1, 2, 5); Solid m; m.Def(p);
  printf("v0 %.6f\n", m.Volume());
  RotMatrix mirror; mirror.Def(PI, V3d(0, 0, 1));
  m.MatrixMult(mirror * mirror);
  printf("v1 %.6f\n", m.Volume());
  Solid n = m; n.Scale(-2);
  printf("v2 %.6f\n", n.Volume());
  Solid q; q.Def(p); q.Scale(-2); printf("v3 %.6f\n", q.Volume());
  for (int i = 0; i < 3; ++i) printf("%g %g %g | %g %g %g\n", m.Mesh().vertices[i].x, m.Mesh().vertices[i].y, m.Mesh().vertices[i].z, n.Mesh().vertices[i].x, n.Mesh().vertices[i].y, n.Mesh().vertices[i].z);
}
}
