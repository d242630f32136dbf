/// GalleryPage: the gallery's interactive index.html — a card a scene with its name, section,
/// description, picture (an animated scene as a short video loop, a 3D scene as a glTF model
/// turned with the mouse in three.js) and source code; a search box. The folder is the whole
/// page: styles, script, three.js (Debian's libjs-three, copied) and the models as scripts, so
/// that it works from file:// and from any web server.
#pragma once
#include <string>
#include <vector>

namespace og {
/// One scene on the gallery page: its name, section, description, pictures and source.
struct GalleryCard {
  std::string name, module, section, description;
  bool is3d = false;
  std::string picture;  // the PNG, relative to the folder
  std::string vector;   // the SVG
  std::string loop;     // a video of the first frames, or empty
  std::string model;    // a glTF binary (GLB), or empty
  std::string source;   // the scene file's text
  std::string error;    // the scene failed: why (no pictures then)
};

class GalleryPage {
 public:
  void Add(GalleryCard card) { cards_.push_back(std::move(card)); }
  // Writes index.html, gallery.css, gallery.js and, with a model, three/ and models/NAME.js
  // (the model as base64: browsers load no files by script from file://). Throws og::Error
  // naming the file that cannot be written, or libjs-three when it is missing.
  void Write(const std::string& folder) const;

  // The page's HTML (for tests).
  std::string Html() const;

 private:
  std::vector<GalleryCard> cards_;
};

}  // namespace og
