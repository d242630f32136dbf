// Installation: an installed prefix is recognised by its share/opengeom, and its paths lie under
// it wherever it is; without one the build tree's paths are used.
#include "og/core/installation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

fs::path FakePrefix(const std::string& name) {
  const fs::path prefix = fs::temp_directory_path() / ("og_installation_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(prefix);
  fs::create_directories(prefix / "share" / "opengeom" / "examples" / "handbook");
  std::ofstream(prefix / "share" / "opengeom" / "scene_wrapper.cpp.in") << "// wrapper\n";
  std::ofstream(prefix / "share" / "opengeom" / "examples" / "handbook" / "circumcircle.cpp") << "// scene\n";
  return prefix;
}

TEST(Installation, APrefixWithItsShareFolderIsInstalledThere) {
  const fs::path prefix = FakePrefix("installed");
  const og::Installation at = og::Installation::Find(prefix.string());
  EXPECT_TRUE(at.installed);
  EXPECT_EQ(at.prefix, prefix.string());
  EXPECT_EQ(at.include_dir, (prefix / "include" / "opengeom").string());
  EXPECT_EQ(at.scene_wrapper, (prefix / "share" / "opengeom" / "scene_wrapper.cpp.in").string());
  EXPECT_EQ(at.data_dir, (prefix / "share" / "opengeom" / "examples" / "data").string());
  EXPECT_FALSE(at.compiler.empty());
  // a gallery scene registered with a path of a build tree that is gone
  EXPECT_EQ(at.SceneFile("/gone/tree/examples/handbook/circumcircle.cpp"),
            (prefix / "share" / "opengeom" / "examples" / "handbook" / "circumcircle.cpp").string());
  // a gallery scene, registered by its path under examples/
  EXPECT_EQ(at.SceneFile("handbook/circumcircle.cpp"),
            (prefix / "share" / "opengeom" / "examples" / "handbook" / "circumcircle.cpp").string());
  fs::remove_all(prefix);
}

TEST(Installation, WithoutAShareFolderTheBuildTreeIsUsed) {
  for (const std::string& prefix : {std::string(), fs::temp_directory_path().string()}) {
    const og::Installation at = og::Installation::Find(prefix);
    EXPECT_FALSE(at.installed) << prefix;
    EXPECT_EQ(at.include_dir, std::string(OG_SOURCE_DIR) + "/include");
    EXPECT_TRUE(fs::is_regular_file(at.scene_wrapper)) << at.scene_wrapper;
    EXPECT_TRUE(fs::is_regular_file(fs::path(at.data_dir) / "teddy.off")) << at.data_dir;
    EXPECT_TRUE(fs::is_regular_file(fs::path(at.include_dir) / "opengeom.h"));
  }
  // the test program lies in the build tree: its installation is the build tree
  EXPECT_FALSE(og::Installation::Current().installed);
  const std::string here = std::string(OG_SOURCE_DIR) + "/examples/handbook/circumcircle.cpp";
  EXPECT_EQ(og::Installation::Current().SceneFile(here), here);
  EXPECT_EQ(og::Installation::Current().SceneFile("handbook/circumcircle.cpp"), here);
}

}  // namespace
