// The gallery's page: what a card shows, HTML escaping, and the folder it writes — the models
// as base64 scripts beside three.js, so that the page works from file://.
#include "og/app/gallery_page.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "og/render/image.h"
#include "og_command.h"

namespace {

using namespace og::og_command;

og::GalleryCard Card(const std::string& name, bool is3d) {
  og::GalleryCard c;
  c.name = name;
  c.module = "handbook";
  c.section = "1.4";
  c.description = "the angle <at> the \"periphery\"";
  c.is3d = is3d;
  c.picture = name + ".png";
  c.vector = name + ".svg";
  c.source = "if ( a < b && c > d ) { }";
  return c;
}

TEST(GalleryPage, ACardShowsNameSectionDescriptionAndEscapedSource) {
  og::GalleryPage page;
  og::GalleryCard loop = Card("circumference", false);
  loop.loop = "circumference.mp4";
  page.Add(loop);
  page.Add(Card("circumcircle", false));
  const std::string html = page.Html();
  EXPECT_NE(html.find("<article class=\"card\" id=\"circumference\" data-search=\"circumference handbook 1.4 the angle "
                      "&lt;at&gt; the &quot;periphery&quot; 2d animated\">"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<h2>circumference</h2>"), std::string::npos);
  EXPECT_NE(html.find("<p class=\"meta\">handbook 1.4 · 2D · animated</p>"), std::string::npos);
  EXPECT_NE(html.find("<video src=\"circumference.mp4\" poster=\"circumference.png\" autoplay loop muted playsinline>"),
            std::string::npos);
  EXPECT_NE(html.find("<pre><code>if ( a &lt; b &amp;&amp; c &gt; d ) { }</code></pre>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"circumcircle.svg\"><img src=\"circumcircle.png\""), std::string::npos);
  EXPECT_NE(html.find("<input id=\"search\""), std::string::npos);
  EXPECT_EQ(html.find("three.min.js"), std::string::npos) << "no models, no three.js";
}

TEST(GalleryPage, AFailedSceneSaysWhy) {
  og::GalleryPage page;
  og::GalleryCard c = Card("broken", false);
  c.error = "Circ2d::Def: the three points are collinear";
  page.Add(c);
  EXPECT_NE(page.Html().find("<p class=\"failed\">failed: Circ2d::Def: the three points are collinear</p>"),
            std::string::npos);
}

// A glTF binary of a red tetrahedron: what a glTF backend gives the page.
std::string Tetrahedron() {
  const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::uint16_t indices[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                     R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],)"
                     R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.8,0.1,0.1,1],"metallicFactor":0}}],)"
                     R"("buffers":[{"byteLength":72}],"bufferViews":[{"buffer":0,"byteLength":48},)"
                     R"({"buffer":0,"byteOffset":48,"byteLength":24}],"accessors":[{"bufferView":0,"componentType":5126,)"
                     R"("count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},{"bufferView":1,"componentType":5123,)"
                     R"("count":12,"type":"SCALAR"}]})";
  json.resize((json.size() + 3) / 4 * 4, ' ');
  std::string bin(72, '\0');
  std::memcpy(bin.data(), positions, 48);
  std::memcpy(bin.data() + 48, indices, 24);
  auto word = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  return "glTF" + word(2) + word(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size())) +
         word(static_cast<std::uint32_t>(json.size())) + "JSON" + json + word(72) + std::string("BIN\0", 4) + bin;
}

// With OG_GALLERY_PAGE_DIR set, writes a page of one 3D card with a real model there, which
// scripts/test-gallery-browser turns in Chromium.
TEST(GalleryPage, APageWithAModelForTheBrowserTest) {
  const char* dir = std::getenv("OG_GALLERY_PAGE_DIR");
  if (!dir) GTEST_SKIP() << "OG_GALLERY_PAGE_DIR is not set";
  fs::create_directories(dir);
  std::ofstream(fs::path(dir) / "tetrahedron.glb", std::ios::binary) << Tetrahedron();
  og::Image white(16, 9);
  std::fill(white.rgba.begin(), white.rgba.end(), 255);
  og::WritePng(white, (fs::path(dir) / "tetrahedron.png").string());
  og::GalleryPage page;
  og::GalleryCard c = Card("tetrahedron", true);
  c.model = "tetrahedron.glb";
  page.Add(c);
  page.Write(dir);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "models" / "tetrahedron.js"));
}

TEST(GalleryPage, AModelIsWrittenAsBase64BesideThreeJs) {
  const fs::path folder = TempFolder("gallery_page");
  std::ofstream(folder / "cube.glb", std::ios::binary) << std::string("Man\0Ma", 6);
  og::GalleryPage page;
  og::GalleryCard c = Card("cube", true);
  c.model = "cube.glb";
  page.Add(c);
  page.Write(folder.string());
  EXPECT_EQ(Slurp(folder / "models" / "cube.js"), "(window.OG_MODELS = window.OG_MODELS || {})[\"cube\"] = \"TWFuAE1h\";\n");
  for (const char* file : {"three.min.js", "OrbitControls.js", "GLTFLoader.js"})
    EXPECT_TRUE(fs::file_size(folder / "three" / file) > 1000) << file;
  const std::string html = Slurp(folder / "index.html");
  EXPECT_NE(html.find("<div class=\"view viewer\" data-model=\"cube\">"), std::string::npos);
  const auto three = html.find("<script src=\"three/three.min.js\">");
  const auto model = html.find("<script src=\"models/cube.js\">");
  const auto script = html.find("<script src=\"gallery.js\">");
  EXPECT_TRUE(three < model && model < script) << html;
  EXPECT_NE(Slurp(folder / "gallery.js").find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(Slurp(folder / "gallery.css").find(".card"), std::string::npos);
}

}  // namespace
