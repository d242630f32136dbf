#include "og/app/gallery_page.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/core/read_file.h"

namespace og {

namespace fs = std::filesystem;

namespace {

// Debian's libjs-three: three.js r111 with the classic (non-module) scripts of its examples,
// which a page opened from file:// can load.
constexpr const char* kThreeFolder = "/usr/share/javascript/three";
const char* const kThreeFiles[] = {"three.min.js", "examples/js/controls/OrbitControls.js",
                                   "examples/js/loaders/GLTFLoader.js"};

constexpr const char* kStyle = R"(body { font-family: sans-serif; margin: 1.5em; background: #f4f4f4; }
header { display: flex; gap: 1em; align-items: baseline; flex-wrap: wrap; }
#search { font-size: 110%; padding: 0.3em 0.5em; width: 24em; }
#count { color: #666; }
main { display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr)); gap: 1.2em; }
.card { background: white; border: 1px solid #ccc; border-radius: 6px; padding: 0.8em; }
.card h2 { font-size: 110%; margin: 0; font-family: monospace; }
.meta { color: #666; font-size: 85%; margin: 0.2em 0; }
.description { margin: 0.3em 0 0.6em; }
.view img, .view video, .viewer canvas { width: 100%; display: block; border: 1px solid #ddd; }
.viewer { position: relative; cursor: grab; }
.viewer .hint { position: absolute; right: 0.4em; bottom: 0.3em; font-size: 75%; color: #888; }
.links { font-size: 85%; }
pre { max-height: 24em; overflow: auto; background: #fafafa; font-size: 80%; padding: 0.5em; }
.failed { color: #a00; }
)";

// The search box filters the cards; a 3D card's viewer is made while the card is on the screen
// and released when it leaves (a browser keeps only a few WebGL contexts). window.ogGallery
// gives scripts (the browser test) the viewers.
constexpr const char* kScript = R"JS(// opengeom gallery: search, 3D viewers (three.js, orbit controls).
(function () {
  'use strict';
  const cards = Array.from(document.querySelectorAll('.card'));
  const search = document.getElementById('search');
  const count = document.getElementById('count');

  function filter() {
    const words = search.value.toLowerCase().split(/\s+/).filter(function (w) { return w; });
    let shown = 0;
    cards.forEach(function (card) {
      const match = words.every(function (w) { return card.dataset.search.includes(w); });
      card.hidden = !match;
      if (match) shown += 1;
    });
    count.textContent = shown + ' of ' + cards.length + ' scenes';
  }
  search.addEventListener('input', filter);
  filter();

  function decode(base64) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i += 1) bytes[i] = text.charCodeAt(i);
    return bytes.buffer;
  }

  function Viewer(element) {
    this.element = element;
    this.name = element.dataset.model;
    this.ready = false;
  }

  Viewer.prototype.open = function () {
    if (this.renderer || typeof THREE === 'undefined') return;
    const width = this.element.clientWidth || 480;
    const height = Math.round(width * 9 / 16);
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setSize(width, height);
    renderer.setClearColor(0xffffff, 1);
    this.element.insertBefore(renderer.domElement, this.element.firstChild);
    const picture = this.element.querySelector('img');
    if (picture) picture.hidden = true;
    const scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const camera = new THREE.PerspectiveCamera(35, width / height, 0.01, 1000);
    const light = new THREE.DirectionalLight(0xffffff, 0.65);
    camera.add(light);
    light.position.set(0.3, 1, 1);
    scene.add(camera);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    const self = this;
    this.renderer = renderer;
    this.scene = scene;
    this.camera = camera;
    this.controls = controls;
    controls.addEventListener('change', function () { self.render(); });
    new THREE.GLTFLoader().parse(decode(window.OG_MODELS[this.name]), '', function (gltf) {
      scene.add(gltf.scene);
      self.frame(gltf);
      self.ready = true;
      self.element.classList.add('ready');
    }, function (error) { console.error('opengeom gallery: ' + self.name + ': ' + error); });
  };

  // The model's camera when it has one, else a view from the front, right and above; the
  // orbit centre is the middle of the model's box.
  Viewer.prototype.frame = function (gltf) {
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-6);
    const distance = radius / Math.sin(this.camera.fov / 2 * Math.PI / 180) * 1.05;
    let direction = new THREE.Vector3(1, 0.8, 1.4);
    if (gltf.cameras && gltf.cameras.length) {
      gltf.scene.updateMatrixWorld(true);
      const eye = new THREE.Vector3().setFromMatrixPosition(gltf.cameras[0].matrixWorld);
      if (eye.distanceTo(centre) > 0) direction = eye.sub(centre);
    }
    this.camera.position.copy(centre).add(direction.normalize().multiplyScalar(distance));
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.render();
  };

  Viewer.prototype.render = function () {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  };

  Viewer.prototype.close = function () {
    if (!this.renderer) return;
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.renderer.domElement.remove();
    this.renderer = null;
    this.ready = false;
    this.element.classList.remove('ready');
    const picture = this.element.querySelector('img');
    if (picture) picture.hidden = false;
  };

  // RGBA of the canvas, bottom row first.
  Viewer.prototype.pixels = function () {
    const gl = this.renderer.getContext();
    const out = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  };

  const viewers = Array.from(document.querySelectorAll('.viewer')).map(function (e) { return new Viewer(e); });
  if ('IntersectionObserver' in window) {
    const observer = new IntersectionObserver(function (entries) {
      entries.forEach(function (entry) {
        const viewer = viewers.find(function (v) { return v.element === entry.target; });
        if (entry.isIntersecting) viewer.open(); else viewer.close();
      });
    });
    viewers.forEach(function (v) { observer.observe(v.element); });
  } else {
    viewers.forEach(function (v) { v.open(); });
  }
  window.ogGallery = { viewers: viewers, filter: filter };
})();
)JS";

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Base64(const std::string& bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string CardHtml(const GalleryCard& c) {
  std::ostringstream out;
  const std::string search = Lower(c.name + " " + c.module + " " + c.section + " " + c.description +
                                   (c.is3d ? " 3d" : " 2d") + (c.loop.empty() ? "" : " animated"));
  out << "<article class=\"card\" id=\"" << Escape(c.name) << "\" data-search=\"" << Escape(search) << "\">\n"
      << "<h2>" << Escape(c.name) << "</h2>\n<p class=\"meta\">" << Escape(c.module) << " " << Escape(c.section)
      << (c.is3d ? " · 3D" : " · 2D") << (c.loop.empty() ? "" : " · animated") << "</p>\n"
      << "<p class=\"description\">" << Escape(c.description) << "</p>\n";
  if (!c.error.empty()) {
    out << "<p class=\"failed\">failed: " << Escape(c.error) << "</p>\n</article>\n";
    return out.str();
  }
  if (!c.model.empty()) {
    out << "<div class=\"view viewer\" data-model=\"" << Escape(c.name) << "\"><img src=\"" << Escape(c.picture)
        << "\" alt=\"" << Escape(c.name) << "\"><span class=\"hint\">drag to turn, wheel to zoom</span></div>\n";
  } else if (!c.loop.empty()) {
    out << "<div class=\"view\"><video src=\"" << Escape(c.loop) << "\" poster=\"" << Escape(c.picture)
        << "\" autoplay loop muted playsinline></video></div>\n";
  } else {
    out << "<div class=\"view\"><a href=\"" << Escape(c.vector) << "\"><img src=\"" << Escape(c.picture)
        << "\" alt=\"" << Escape(c.name) << "\"></a></div>\n";
  }
  out << "<p class=\"links\"><a href=\"" << Escape(c.picture) << "\">PNG</a> · <a href=\"" << Escape(c.vector)
      << "\">SVG</a>";
  if (!c.loop.empty()) out << " · <a href=\"" << Escape(c.loop) << "\">video</a>";
  if (!c.model.empty()) out << " · <a href=\"" << Escape(c.model) << "\">glTF</a>";
  out << "</p>\n";
  if (!c.source.empty())
    out << "<details><summary>source code</summary><pre><code>" << Escape(c.source) << "</code></pre></details>\n";
  out << "</article>\n";
  return out.str();
}

bool HasModels(const std::vector<GalleryCard>& cards) {
  for (const GalleryCard& c : cards)
    if (!c.model.empty()) return true;
  return false;
}

}  // namespace

std::string GalleryPage::Html() const {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>opengeom gallery</title>\n<link rel=\"stylesheet\" href=\"gallery.css\">\n</head><body>\n"
         "<header><h1>opengeom gallery</h1><input id=\"search\" type=\"search\" "
         "placeholder=\"search names, sections, descriptions\" aria-label=\"search\"><span id=\"count\"></span>"
         "</header>\n<main>\n";
  for (const GalleryCard& c : cards_) out << CardHtml(c);
  out << "</main>\n";
  if (HasModels(cards_)) {
    for (const char* file : kThreeFiles) out << "<script src=\"three/" << fs::path(file).filename().string() << "\"></script>\n";
    for (const GalleryCard& c : cards_)
      if (!c.model.empty()) out << "<script src=\"models/" << Escape(c.name) << ".js\"></script>\n";
  }
  out << "<script src=\"gallery.js\"></script>\n</body></html>\n";
  return out.str();
}

void GalleryPage::Write(const std::string& folder_name) const {
  const fs::path folder(folder_name);
  if (HasModels(cards_)) {
    std::error_code ec;
    fs::create_directories(folder / "three", ec);
    fs::create_directories(folder / "models", ec);
    for (const char* file : kThreeFiles) {
      const fs::path from = fs::path(kThreeFolder) / file;
      if (!fs::is_regular_file(from, ec))
        throw Error("the gallery's 3D views need three.js: " + from.string() + " is missing (apt-get install libjs-three)");
      AtomicFile::WriteText((folder / "three" / from.filename()).string(), ReadFile(from.string()));
    }
    for (const GalleryCard& c : cards_)
      if (!c.model.empty())
        AtomicFile::WriteText((folder / "models" / (c.name + ".js")).string(),
                              "(window.OG_MODELS = window.OG_MODELS || {})[\"" + c.name + "\"] = \"" +
                                  Base64(ReadFile((folder / c.model).string())) + "\";\n");
  }
  AtomicFile::WriteText((folder / "gallery.css").string(), kStyle);
  AtomicFile::WriteText((folder / "gallery.js").string(), kScript);
  AtomicFile::WriteText((folder / "index.html").string(), Html());
}

}  // namespace og
