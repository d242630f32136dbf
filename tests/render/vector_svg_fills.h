// A reader of the filled paths of the SVG files SvgSink writes, for the tests that check their
// geometry and colours: each fill's loops in pixels and its paint, a colour or a linear gradient
// with its ends in pixels and its stops, whatever the encoding (pixels to 1/100, or the surfaces'
// group scaled to 1/20 pixel with relative steps and gradients inheriting from templates).
#pragma once
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "og/core/real.h"

namespace og::vector_tools {

using SvgPoint = std::pair<Real, Real>;

// 8-bit channels of `#rgb` or `#rrggbb`.
inline std::array<int, 3> SvgRgb(const std::string& hex) {
  std::array<int, 3> rgb{};
  const bool shorter = hex.size() == 4;
  for (int k = 0; k < 3; ++k)
    rgb[k] = shorter ? 17 * std::stoi(hex.substr(1 + k, 1), nullptr, 16) : std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16);
  return rgb;
}

struct SvgLinear {
  Real x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // pixels
  std::string from = "#000000", to = "#000000";
  // The colour it paints at a point (8-bit levels, padded beyond its ends).
  std::array<Real, 3> At(Real x, Real y) const {
    const Real dx = x2 - x1, dy = y2 - y1, length2 = dx * dx + dy * dy;
    const Real t = length2 > 0 ? std::clamp(((x - x1) * dx + (y - y1) * dy) / length2, 0.0, 1.0) : 0.0;
    const auto a = SvgRgb(from), b = SvgRgb(to);
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
  }
};

struct SvgFill {
  std::vector<std::vector<SvgPoint>> loops;  // pixels
  std::string colour;                        // "#rrggbb" or "#rgb"; empty for a gradient
  std::string gradient;                      // the gradient's id
  SvgLinear linear;                          // the gradient, resolved
  bool surface = false;                      // in the surfaces' scaled group
};

// The loops of a path's d (M, m, L, l, Z, z with implicit repetition), divided by `units` (the
// units a pixel).
inline std::vector<std::vector<SvgPoint>> SvgLoops(const std::string& d, Real units) {
  std::vector<std::vector<SvgPoint>> loops;
  std::size_t at = 0;
  char command = 'M';
  Real x = 0, y = 0, start_x = 0, start_y = 0;
  const auto number = [&]() {
    char* end = nullptr;
    const Real v = std::strtod(d.c_str() + at, &end);
    at = static_cast<std::size_t>(end - d.c_str());
    return v;
  };
  while (at < d.size()) {
    const char c = d[at];
    if (c == ' ' || c == ',') {
      ++at;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      ++at;
      if (c == 'Z' || c == 'z') {
        x = start_x, y = start_y;
        continue;
      }
      command = c;
      continue;
    }
    const Real a = number(), b = number();
    if (command == 'M' || command == 'm') {
      x = command == 'M' ? a : x + a, y = command == 'M' ? b : y + b;
      start_x = x, start_y = y;
      loops.push_back({{x / units, y / units}});
      command = command == 'M' ? 'L' : 'l';
    } else if (command == 'L' || command == 'l') {
      x = command == 'L' ? a : x + a, y = command == 'L' ? b : y + b;
      loops.back().push_back({x / units, y / units});
    } else {
      return {};  // arcs: not a surface
    }
  }
  return loops;
}

// Every filled path of the file in order (strokes left out).
inline std::vector<SvgFill> SvgFills(const std::string& svg) {
  struct Gradient {
    std::string href;
    std::map<std::string, std::string> attributes;
    std::vector<std::string> stops;
  };
  std::map<std::string, Gradient> gradients;
  std::vector<SvgFill> fills;
  std::vector<Real> units = {1};  // of the groups open: units a pixel
  std::string open_gradient;
  const std::regex element(R"re(<(/?)(g|path|linearGradient|stop)\b([^>]*)>)re");
  const std::regex attribute(R"re(([a-zA-Z0-9:-]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element); it != std::sregex_iterator(); ++it) {
    const std::string closing = (*it)[1], name = (*it)[2], text = (*it)[3];
    std::map<std::string, std::string> a;
    for (auto m = std::sregex_iterator(text.begin(), text.end(), attribute); m != std::sregex_iterator(); ++m) a[(*m)[1]] = (*m)[2];
    if (name == "g") {
      if (!closing.empty()) {
        if (units.size() > 1) units.pop_back();
        continue;
      }
      Real u = units.back();
      if (a.count("transform")) {
        const std::string& t = a["transform"];
        u *= std::round(1 / std::strtod(t.c_str() + t.find('(') + 1, nullptr));
      }
      units.push_back(u);
    } else if (name == "linearGradient") {
      if (!closing.empty()) {
        open_gradient.clear();
        continue;
      }
      Gradient& g = gradients[a["id"]];
      g.attributes = a;
      g.href = a.count("href") ? a["href"].substr(1) : a.count("xlink:href") ? a["xlink:href"].substr(1) : "";
      open_gradient = text.empty() || text.back() != '/' ? a["id"] : "";
    } else if (name == "stop") {
      if (!open_gradient.empty()) gradients[open_gradient].stops.push_back(a["stop-color"].empty() ? "#000000" : a["stop-color"]);
    } else if (name == "path") {
      const std::string fill = a.count("fill") ? a["fill"] : "currentColor";
      if (fill == "none") continue;
      SvgFill f;
      f.surface = units.back() != 1;
      f.loops = SvgLoops(a["d"], units.back());
      if (fill == "currentColor") {
        f.colour = a["color"];
      } else if (fill.rfind("url(#", 0) == 0) {
        f.gradient = fill.substr(5, fill.size() - 6);
        // Its stops and ends, from it or the templates it inherits from.
        std::vector<std::string> stops;
        std::map<std::string, std::string> ends;
        for (std::string id = f.gradient; !id.empty() && gradients.count(id); id = gradients[id].href) {
          if (stops.empty()) stops = gradients[id].stops;
          for (const char* key : {"x1", "y1", "x2", "y2"})
            if (!ends.count(key) && gradients[id].attributes.count(key)) ends[key] = gradients[id].attributes[key];
        }
        const auto end = [&](const char* key) { return ends.count(key) ? std::stod(ends[key]) / units.back() : 0.0; };
        f.linear = {end("x1"), end("y1"), end("x2"), end("y2"), stops.size() > 0 ? stops[0] : "#000000", stops.size() > 1 ? stops[1] : "#000000"};
      } else {
        f.colour = fill;
      }
      fills.push_back(std::move(f));
    }
  }
  return fills;
}

}  // namespace og::vector_tools
