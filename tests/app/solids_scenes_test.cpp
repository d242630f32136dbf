// The solids and camera scenes of handbook 3.1–3.2: reference images, the facts each picture
// rests on (coinciding images, floor contact, accumulated camera moves), and their errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/image.h"
#include "og_command.h"

namespace og {
namespace {

namespace fs = std::filesystem;

fs::path Folder() {
  static const fs::path folder = [] {
    fs::path f = fs::temp_directory_path() / ("og_solids_test_" + std::to_string(getpid()));
    fs::remove_all(f);
    fs::create_directories(f);
    return f;
  }();
  return folder;
}

int RunOg(const std::string& args, std::string* err = nullptr) {
  const og_command::Result r = og_command::Og(args);
  if (err) *err = r.err;
  return r.status;
}

// The committed references were rendered by this renderer on Mesa llvmpipe; other rasterisers
// differ by antialiasing at edges, which the tolerances allow.
void ExpectMatchesReference(const std::string& scene) {
  const Image reference = ReadPng(std::string(OG_SOURCE_DIR) + "/tests/reference/" + scene + "_0001.png");
  const fs::path out = Folder() / (scene + ".png");
  ASSERT_EQ(RunOg("render " + scene + " --size " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                " --out '" + out.string() + "'"),
            0);
  const ImageDifference d = CompareImages(ReadPng(out.string()), reference, 64);
  EXPECT_LT(d.mean, 1.0) << "max " << d.max;
  EXPECT_LT(d.fraction_over, 0.005) << "max " << d.max;
}

TEST(SolidsScenes, SomeObjectsMatchesTheReferenceImage) { ExpectMatchesReference("some_objects"); }
TEST(SolidsScenes, TorusAsLocus2MatchesTheReferenceImage) { ExpectMatchesReference("torus_as_locus2"); }

const Frame& Scene(SceneRunner& runner, int k = 1) {
  runner.Start();
  return runner.DrawFrame(k);
}

Real MinZ(const Mesh& m) {
  Real z = 1e300;
  for (const P3d& p : m.vertices) z = std::min(z, p.z);
  return z;
}

TEST(SolidsScenes, SomeObjectsShadesSixSolids) {
  SceneRunner runner(*SceneRegistry::Instance().Find("some_objects"));
  const Frame& frame = Scene(runner);
  int meshes = 0;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item)) {
      ++meshes;
      // every object stands on the tray (the torus as a polygon of 20 points about its tube)
      if (m->style.color != Gray) {
        EXPECT_NEAR(MinZ(*m), 0, 0.02);
      }
    }
  EXPECT_EQ(meshes, 6);
}

// The tribar works because the last cube of bar 1 and the lowest cube of bar 3 have the same
// image: all eight corners coincide, E = ( H, B, 0 ) with T = ( B, H, B − H ) among them.
TEST(SolidsScenes, TribarEndCubesCoincideInTheImage) {
  SceneRunner runner(*SceneRegistry::Instance().Find("tribar"));
  const Frame& frame = Scene(runner);
  const Real H = 6, B = 1;
  EXPECT_EQ(frame.view.Name(), std::string("Ortho3d"));
  for (int i = 0; i < 8; ++i) {
    const V3d c(i & 1 ? B : 0, i & 2 ? B : 0, i & 4 ? B : 0);
    const P3d e = frame.view.ToPixel(P3d(H - B, 0, 0) + c, 1280, 720);
    const P3d t = frame.view.ToPixel(P3d(0, H - B, B - H) + c, 1280, 720);
    EXPECT_NEAR(e.x, t.x, 1e-9) << i;
    EXPECT_NEAR(e.y, t.y, 1e-9) << i;
    EXPECT_LT(e.z, t.z) << i;  // bar 1's cube is the nearer one: it hides bar 3's
  }
  // and the animation gives the trick away
  const Frame& later = runner.DrawFrame(30);
  EXPECT_GT(later.view.ToPixel(P3d(H, B, 0), 1280, 720).Distance(later.view.ToPixel(P3d(B, H, B - H), 1280, 720)), 20);
}

// In frame 1 the three squares show as one cube: their common corner's images coincide.
TEST(SolidsScenes, ReconstructionSquaresMeetOnlyInTheImage) {
  SceneRunner runner(*SceneRegistry::Instance().Find("reconstruction"));
  const Frame& frame = Scene(runner);
  std::vector<const Mesh*> squares;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item)) squares.push_back(m);
  ASSERT_EQ(squares.size(), 3u);
  // vertex 3 of each square is the cube's corner ( A, A, A ), moved along the rays
  const P3d a = frame.view.ToPixel(squares[0]->vertices[2], 1280, 720);
  for (const Mesh* m : squares) {
    const P3d p = frame.view.ToPixel(m->vertices[2], 1280, 720);
    EXPECT_NEAR(p.x, a.x, 1e-9);
    EXPECT_NEAR(p.y, a.y, 1e-9);
  }
  EXPECT_GT(squares[0]->vertices[2].Distance(squares[1]->vertices[2]), 10);  // far apart in space
}

// Three rotations and a translation seat the teddy: its bottom and both feet touch z = 0.
TEST(SolidsScenes, TeddyTouchesTheFloorInThreePoints) {
  SceneRunner runner(*SceneRegistry::Instance().Find("manipulate_camera5"));
  const Frame& frame = Scene(runner);
  const Mesh* teddy = nullptr;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item); m && m->style.color == Brown) teddy = m;
  ASSERT_NE(teddy, nullptr);
  EXPECT_NEAR(MinZ(*teddy), 0, 1e-4);
  std::vector<P3d> contacts;
  for (const P3d& p : teddy->vertices)
    if (p.z < 1e-3 && std::none_of(contacts.begin(), contacts.end(), [&](const P3d& c) { return c.Distance(p) < 0.3; }))
      contacts.push_back(p);
  EXPECT_EQ(contacts.size(), 3u);
}

// Rolling without slipping: in every frame the rockers touch the floor.
TEST(SolidsScenes, RockingHorseStaysOnTheFloor) {
  SceneRunner runner(*SceneRegistry::Instance().Find("rocking_horse"));
  runner.Start();
  for (int k = 1; k <= 60; k += 7) {
    const Frame& frame = runner.DrawFrame(k);
    const Mesh& horse = std::get<Mesh>(frame.items.back());
    EXPECT_NEAR(MinZ(horse), 0, 3e-3) << "frame " << k;  // the rockers are polygons: a sag of 2e-3
  }
}

// manipulate_camera1 moves the camera in Projection::Def, manipulate_camera2 in Animate: in
// the first 60 frames both have turned it by the same angle, drawn or not.
TEST(SolidsScenes, CameraMovesAddUpWhetherInProjectionOrAnimate) {
  SceneRunner one(*SceneRegistry::Instance().Find("manipulate_camera1"));
  SceneRunner two(*SceneRegistry::Instance().Find("manipulate_camera2"));
  const Camera c1 = Scene(one, 40).view.camera;
  const Camera c2 = Scene(two, 40).view.camera;
  EXPECT_LT(c1.eye.Distance(c2.eye), 1e-9);
  // Drawn frame by frame, as in the window (the restart toggles to the normal projection of the
  // cardan joint: the same direction, a zoom of the window instead of the distance).
  SceneRunner again(*SceneRegistry::Instance().Find("manipulate_camera1"));
  again.Start();
  for (int k = 1; k <= 40; ++k) again.DrawFrame(k);
  const Camera& c3 = again.LastFrame().view.camera;
  EXPECT_TRUE(c3.ortho);
  EXPECT_LT(((c3.eye - c3.target).Normalized() - (c1.eye - c1.target).Normalized()).Length(), 1e-12);
  // 39 turns of 2° about the vertical through the target
  const V3d start(18, 18, 12), now = c1.eye - c1.target;
  EXPECT_NEAR(Deg(std::atan2(now.y, now.x) - std::atan2(start.y, start.x)), 78, 1e-9);
}

// Bad input in a user's scene: one line on stderr naming the scene and the rule, no file.
void ExpectSceneError(const std::string& name, const std::string& body, const std::string& needle) {
  const fs::path file = Folder() / (name + ".cpp");
  std::ofstream(file) << "#include \"opengeom.h\"\n#include \"defaults3d.h\"\n" << body << "\n";
  const fs::path png = Folder() / (name + ".png");
  std::string err;
  EXPECT_NE(RunOg("run '" + file.string() + "' --render --out '" + png.string() + "'", &err), 0);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(name + ".cpp: Scene::Init in frame 1: " + needle), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(png));
}

TEST(SolidsScenes, BadInputIsOneLineNamingTheRule) {
  ExpectSceneError("missing_model", "Cad3Data D;\nvoid Scene::Init( ) { D.ReadNewMember( \"no_such_model.obj\" ); }\nvoid Scene::Draw( ) { D.Shade( ); }",
                   "Cad3Data::ReadNewMember: cannot find the model file 'no_such_model.obj'");
  ExpectSceneError("corrupt_model",
                   "Cad3Data D;\nvoid Scene::Init( ) { D.ReadNewMember( \"" + std::string(OG_SOURCE_DIR) +
                       "/tests/data/corrupt.ply\" ); }\nvoid Scene::Draw( ) { D.Shade( ); }",
                   "Cad3Data::ReadNewMember: '");
  ExpectSceneError("zero_axis", "RegPrism P;\nvoid Scene::Init( ) { P.Def( Gray, 1, 2, 6, SOLID, StrL3d( Origin, V3d( 0, 0, 0 ) ) ); }\nvoid Scene::Draw( ) { P.Shade( ); }",
                   "StrL3d::Def: the direction is zero");
  ExpectSceneError("flat_plane", "Plane E;\nvoid Scene::Init( ) { E.Def( P3d( 0, 0, 0 ), P3d( 1, 1, 1 ), P3d( 2, 2, 2 ) ); }\nvoid Scene::Draw( ) { }",
                   "Plane::Def: the three points are collinear");
}

TEST(SolidsScenes, CameraWithTheEyeAtTheTargetIsAnError) {
  const fs::path file = Folder() / "eye_at_target.cpp";
  std::ofstream(file) << R"(#include "opengeom.h"
void Scene::Init( ) { }
void Scene::Draw( ) { }
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }
void Projection::Def( ) { if ( VeryFirstTime( ) ) { DefaultCamera( 10, 0, 0 ); ChangeTarget( 10, 0, 0 ); } }
)";
  std::string err;
  EXPECT_NE(RunOg("run '" + file.string() + "' --render --out '" + (Folder() / "eye.png").string() + "'", &err), 0);
  EXPECT_NE(err.find("eye_at_target.cpp: Projection::Def in frame 1: ChangeTarget: the target equals the eye point"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Folder() / "eye.png"));
}

TEST(SolidsScenes, SetDepthRangeNeedsMinBelowMax) {
  const fs::path file = Folder() / "depth_range.cpp";
  std::ofstream(file) << R"(#include "opengeom.h"
void Scene::Init( ) { }
void Scene::Draw( ) { }
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }
void Projection::Def( ) { if ( VeryFirstTime( ) ) { DefaultCamera( 10, 0, 0 ); SetDepthRange( 4, -4 ); } }
)";
  std::string err;
  EXPECT_NE(RunOg("run '" + file.string() + "' --render --out '" + (Folder() / "d.png").string() + "'", &err), 0);
  EXPECT_NE(err.find("depth_range.cpp: Projection::Def in frame 1: SetDepthRange: the range needs finite min < max"), std::string::npos) << err;
}

}  // namespace
}  // namespace og
