#include "og/app/frame_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace og {
namespace {

using nlohmann::json;

// JSON has no NaN: a non-finite coordinate is written as null, so it shows instead of hiding.
json Number(Real x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json Point(const P3d& p) { return json::array({Number(p.x), Number(p.y), Number(p.z)}); }

json StyleJson(const Style& s) {
  return {{"color", s.color.Hex()}, {"opacity", s.color.a}, {"weight", s.weight}, {"zbuffer", s.zbuffer},
          {"offset", s.offset}};
}

json Points(const std::vector<P3d>& points) {
  json a = json::array();
  for (const auto& p : points) a.push_back(Point(p));
  return a;
}

struct ItemToJson {
  json operator()(const Polyline& l) const {
    return {{"type", "polyline"}, {"closed", l.closed}, {"points", Points(l.points)}, {"style", StyleJson(l.style)}};
  }
  json operator()(const FilledPolygon& p) const {
    json loops = json::array();
    for (const auto& loop : p.loops) loops.push_back(Points(loop));
    return {{"type", "polygon"}, {"loops", loops}, {"style", StyleJson(p.style)}};
  }
  json operator()(const CircleArc& a) const {
    return {{"type", "arc"}, {"center", json::array({Number(a.center.x), Number(a.center.y)})},
            {"radius", Number(a.radius)}, {"start", Number(a.start)}, {"sweep", Number(a.sweep)},
            {"filled", a.filled}, {"style", StyleJson(a.style)}};
  }
  json operator()(const Text& t) const {
    static const char* align[] = {"left", "center", "right"};
    return {{"type", "text"}, {"position", Point(t.position)}, {"text", t.text}, {"size", t.size},
            {"align", align[static_cast<int>(t.align)]}, {"style", StyleJson(t.style)}};
  }
  json operator()(const Mesh& m) const {
    return {{"type", "mesh"}, {"vertices", m.vertices.size()}, {"triangles", m.indices.size() / 3},
            {"reflecting", m.reflecting}, {"style", StyleJson(m.style)}};
  }
  // The pixels are not written: only what the picture is and where it lies.
  json operator()(const PixelImage& m) const {
    return {{"type", "image"}, {"width", m.width}, {"height", m.height},
            {"rectangle", json::array({Number(m.x1), Number(m.x2), Number(m.y1), Number(m.y2)})},
            {"style", StyleJson(m.style)}};
  }
};

json ViewJson(const View& v) {
  json j = {{"kind", v.Name()}};
  if (v.Is2d()) {
    j["window"] = {v.window.x1, v.window.x2, v.window.y1, v.window.y2};
  } else {
    j["eye"] = Point(v.camera.eye);
    j["target"] = Point(v.camera.target);
  }
  return j;
}

}  // namespace

std::string FrameToJson(const Frame& frame, int indent) {
  json items = json::array();
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    json item = std::visit(ItemToJson{}, frame.items[i]);
    if (frame.IsEssential(i)) item["essential"] = true;
    items.push_back(std::move(item));
  }
  json j = {{"frame", frame.number}, {"view", ViewJson(frame.view)}, {"background", frame.background.Hex()},
            {"size", json::array({frame.width, frame.height})}, {"items", items}};
  if (frame.shadows) {  // CastShadows: the light that casts them
    const ShadowLight light = frame.Light();
    j["shadows"] = light.central ? json{{"light", "central"}, {"point", {light.position.x, light.position.y, light.position.z}}}
                                 : json{{"light", "parallel"}, {"direction", {light.direction.x, light.direction.y, light.direction.z}}};
  }
  // Text of a scene may hold any bytes: invalid UTF-8 becomes U+FFFD, as the renderers draw it.
  return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace og
