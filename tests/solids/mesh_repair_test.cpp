// The crossing test of the Boolean operations' results (FindCrossing): faces that meet other than
// in what they share.
#include <gtest/gtest.h>

#include <string>

#include "../../src/solids/cgal_types.h"
#include "og/solids/triangle_mesh.h"

namespace og {
namespace {

// A face with two corners in one point (rounding a result to doubles can make one) beside a face
// with a corner there: each corner of either is matched once, so the shared corners stay
// distinct. They were not, and the test read past a triangle's three corners (AddressSanitizer,
// `scripts/sanitize-scenes` on menger_sponge). A degenerate face counts as a crossing, so that the
// Boolean operation keeps its exact result.
TEST(MeshRepair, AFaceWithTwoCornersInOnePointBesideAnotherIsACrossing) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  const solids_detail::FastMesh mesh = solids_detail::ToFastMesh(m);
  std::string which;
  EXPECT_TRUE(solids_detail::FindCrossing(mesh, nullptr, &which));
  EXPECT_FALSE(which.empty());
}

// Two faces sharing an edge and folded apart, and sharing a corner only: no crossing.
TEST(MeshRepair, FacesThatShareAnEdgeOrACornerDoNotCross) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}, {-1, -2, -1}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 4, 5}};
  EXPECT_FALSE(solids_detail::FindCrossing(solids_detail::ToFastMesh(m), nullptr, nullptr));
}

}  // namespace
}  // namespace og
