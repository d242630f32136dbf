// 3D scenes at 1280×720 on the software renderer (Mesa llvmpipe): the whole frame of some_objects
// and torus_as_locus2 (Projection::Def + Draw + OpenGL draw), next to a bare OpenGL program that
// draws the same triangles and lines from one buffer; and the tessellation of a parametric
// surface of 1000 × 1000 vertices with normals. Results: bench/README.md.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/geo3d/param_surface.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
// llvmpipe on this machine takes a few hundred frames to reach its steady pace (frame times fall
// from about 18 ms to 13.5 ms over the first 300 frames of some_objects, in the bare program too),
// so every benchmark below draws this many frames before it measures.
constexpr int kWarmUpFrames = 300;

// The renderer's path: build the frame as the window does every frame, then draw it.
void BM_SceneFrame(benchmark::State& state, const char* name) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  HeadlessGl gl(kWidth, kHeight);
  gl.Render(runner.Draw());  // shaders, glyph atlas
  for (int i = 0; i < kWarmUpFrames; ++i) {
    gl.Draw(runner.Draw());
    gl.Finish();
  }
  for (auto _ : state) {
    gl.Draw(runner.Draw());
    gl.Finish();
  }
  state.counters["draw_calls"] = gl.LastStats().draw_calls;
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SceneFrame, some_objects, "some_objects")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SceneFrame, torus_as_locus2, "torus_as_locus2")->Unit(benchmark::kMillisecond)->UseRealTime();

// The renderer alone on a frame built once (batching, upload, draw).
void BM_SceneGlOnly(benchmark::State& state, const char* name) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  const Frame frame = runner.Draw();
  HeadlessGl gl(kWidth, kHeight);
  gl.Render(frame);
  for (int i = 0; i < kWarmUpFrames; ++i) {
    gl.Draw(frame);
    gl.Finish();
  }
  for (auto _ : state) {
    gl.Draw(frame);
    gl.Finish();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SceneGlOnly, some_objects, "some_objects")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SceneGlOnly, torus_as_locus2, "torus_as_locus2")->Unit(benchmark::kMillisecond)->UseRealTime();

// A minimal OpenGL 3.3 program: position, normal and colour a vertex, the same light (ambient,
// diffuse, and the specular term of REFLECTING surfaces), GL_TRIANGLES and one-pixel GL_LINES,
// into HeadlessGl's multisampled framebuffer.
const char* kBareVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_shading;
uniform mat4 u_world_to_clip;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
flat out float v_shading;
void main() {
  v_world = a_position;
  v_normal = a_normal;
  v_color = a_color;
  v_shading = a_shading;
  gl_Position = u_world_to_clip * vec4(a_position, 1.0);
}
)";
const char* kBareFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
flat in float v_shading;
uniform vec3 u_light;
uniform vec3 u_eye;
out vec4 o_color;
void main() {
  vec4 color = v_color;
  if (v_shading > 0.5) {
    vec3 n = normalize(v_normal), v = normalize(u_eye - v_world);
    if (dot(n, v) < 0.0) n = -n;
    color.rgb *= 0.3 + 0.7 * max(dot(n, u_light), 0.0);
    if (v_shading > 1.5) color.rgb += vec3(0.45 * pow(max(dot(n, normalize(u_light + v)), 0.0), 40.0));
  }
  o_color = vec4(min(color.rgb, vec3(1.0)), color.a);
}
)";

struct BareVertex {
  float p[3], n[3], c[4], shading;
};

GLuint Compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("bare shader does not compile");
  return s;
}

// The frame's triangles and line segments as flat vertex arrays (meshes with their normals).
void Collect(const Frame& frame, std::vector<BareVertex>& triangles, std::vector<BareVertex>& lines) {
  auto vertex = [](const P3d& p, const V3d& n, const Color& c, float shading) {
    return BareVertex{{float(p.x), float(p.y), float(p.z)}, {float(n.x), float(n.y), float(n.z)}, {c.r, c.g, c.b, c.a}, shading};
  };
  for (const auto& item : frame.items) {
    if (const auto* m = std::get_if<Mesh>(&item)) {
      const bool smooth = m->normals.size() == m->vertices.size();
      for (std::size_t i = 0; i + 2 < m->indices.size(); i += 3) {
        const P3d& a = m->vertices[m->indices[i]];
        const V3d flat = ((m->vertices[m->indices[i + 1]] - a) ^ (m->vertices[m->indices[i + 2]] - a));
        for (int k = 0; k < 3; ++k) {
          const auto j = m->indices[i + static_cast<std::size_t>(k)];
          triangles.push_back(vertex(m->vertices[j], smooth ? m->normals[j] : flat, m->style.color, m->reflecting ? 2.0f : 1.0f));
        }
      }
    } else if (const auto* l = std::get_if<Polyline>(&item)) {
      for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
        lines.push_back(vertex(l->points[i], V3d(), l->style.color, 0));
        lines.push_back(vertex(l->points[i + 1], V3d(), l->style.color, 0));
      }
    }
  }
}

// upload_each_frame: the buffer is filled again every frame, as the renderer streams its batches.
void BM_BareGl(benchmark::State& state, const char* name, bool upload_each_frame) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  const Frame frame = runner.Draw();
  HeadlessGl gl(kWidth, kHeight);
  gl.Draw(frame);  // makes the context current and binds its framebuffer
  std::vector<BareVertex> triangles, lines;
  Collect(frame, triangles, lines);
  const GLuint program = glCreateProgram();
  glAttachShader(program, Compile(GL_VERTEX_SHADER, kBareVertex));
  glAttachShader(program, Compile(GL_FRAGMENT_SHADER, kBareFragment));
  glLinkProgram(program);
  glUseProgram(program);
  const Mat4 m = frame.view.WorldToClip(kWidth, kHeight);
  float matrix[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix[c * 4 + r] = static_cast<float>(m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
  glUniformMatrix4fv(glGetUniformLocation(program, "u_world_to_clip"), 1, GL_FALSE, matrix);
  const V3d light = frame.light.Normalized();
  glUniform3f(glGetUniformLocation(program, "u_light"), float(light.x), float(light.y), float(light.z));
  const P3d& eye = frame.view.camera.eye;
  glUniform3f(glGetUniformLocation(program, "u_eye"), float(eye.x), float(eye.y), float(eye.z));
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  std::vector<BareVertex> all = triangles;
  all.insert(all.end(), lines.begin(), lines.end());
  const auto bytes = static_cast<GLsizeiptr>(all.size() * sizeof(BareVertex));
  glBufferData(GL_ARRAY_BUFFER, bytes, all.data(), GL_STREAM_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(BareVertex), reinterpret_cast<void*>(offsetof(BareVertex, p)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(BareVertex), reinterpret_cast<void*>(offsetof(BareVertex, n)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(BareVertex), reinterpret_cast<void*>(offsetof(BareVertex, c)));
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(BareVertex), reinterpret_cast<void*>(offsetof(BareVertex, shading)));
  for (GLuint a = 0; a < 4; ++a) glEnableVertexAttribArray(a);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glClearColor(1, 1, 1, 1);
  const auto draw = [&] {
    if (upload_each_frame) glBufferData(GL_ARRAY_BUFFER, bytes, all.data(), GL_STREAM_DRAW);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
    glDrawArrays(GL_LINES, static_cast<GLint>(triangles.size()), static_cast<GLsizei>(lines.size()));
    glFinish();
  };
  for (int i = 0; i < kWarmUpFrames; ++i) draw();
  for (auto _ : state) draw();
  state.counters["triangles"] = static_cast<double>(triangles.size() / 3);
  state.counters["segments"] = static_cast<double>(lines.size() / 2);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // The picture is really there: count the pixels that are not the white background.
  const Image image = gl.ReadBack();
  int drawn = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) drawn += image.rgba[i] < 250 || image.rgba[i + 2] < 250;
  state.counters["drawn_pixels"] = drawn;
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
}
BENCHMARK_CAPTURE(BM_BareGl, some_objects_static, "some_objects", false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_BareGl, some_objects_upload, "some_objects", true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_BareGl, torus_as_locus2_static, "torus_as_locus2", false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_BareGl, torus_as_locus2_upload, "torus_as_locus2", true)->Unit(benchmark::kMillisecond)->UseRealTime();

// A user's surface as the handbook writes one: only SurfacePoint; normals by central differences.
class UserTorus : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override {
    const Real d = 2 + 0.7 * std::cos(v);
    return P3d(d * std::cos(u), d * std::sin(u), 0.7 * std::sin(v));
  }
};

void BM_TessellateParamSurface(benchmark::State& state) {
  UserTorus t;
  t.Def(Orange, 1000, 1000, 0, 2 * PI, 0, 2 * PI);
  Frame frame;
  ScopedFrame scope(frame);
  for (auto _ : state) {
    frame.Clear();
    t.Shade(SMOOTH);
    benchmark::DoNotOptimize(std::get<Mesh>(frame.items[0]).normals.data());
  }
  state.counters["vertices"] = 1e6;
  state.counters["vertices_per_s"] = benchmark::Counter(1e6 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TessellateParamSurface)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
