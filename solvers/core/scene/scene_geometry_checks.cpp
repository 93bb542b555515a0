#include "core/scene/scene_geometry_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/scene/format_number.hpp"
#include "core/scene/input_error.hpp"
#include "core/scene/segment_distance.hpp"
#include "core/scene/toml_table.hpp"

namespace tf {
namespace {

double bed_distance(const Flume& flume, const Vec2& p) {
  double d = INFINITY;
  for (std::size_t i = 1; i < flume.bathymetry.size(); ++i)
    d = std::min(d, segment_distance(p, flume.bathymetry[i - 1], flume.bathymetry[i]));
  return d;
}

// Tolerance for "on a face": far below any dx, far above rounding of decimal input.
constexpr double kOnFace = 1e-6;

void check_gauges(const Scene& s, TomlTable& root) {
  auto tables = root.tables("gauge");
  for (std::size_t i = 0; i < s.gauges.size(); ++i) {
    const Gauge& g = s.gauges[i];
    if (!g.on_right_wall && !(g.x > 0 && g.x < s.flume.x_end()))
      tables[i].fail("x", "expected gauge '" + g.name + "' inside the flume (0 < x < " +
                              format_number(s.flume.x_end()) + "), got x = " + format_number(g.x));
  }
}

void check_obstacles(const Scene& s, TomlTable& root) {
  auto tables = root.tables("obstacle");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    for (const Vec2& v : s.obstacles[i].vertices) {
      if (!(v.x() > 0 && v.x() < s.flume.x_end()))
        tables[i].fail("vertices", "expected obstacle '" + s.obstacles[i].name +
                                       "' inside the flume (0 < x < " + format_number(s.flume.x_end()) + ")");
      if (v.y() < s.flume.bed_y(v.x()) - kOnFace)
        tables[i].fail("vertices", "expected obstacle '" + s.obstacles[i].name +
                                       "' above the bed; vertex (" + format_number(v.x()) + ", " + format_number(v.y()) +
                                       ") is below it");
    }
  }
}

void check_probes(const Scene& s, TomlTable& root) {
  auto tables = root.tables("probe");
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const PressureProbe& p = s.probes[i];
    double d = 0;
    try {
      d = distance_to_face(s, p.face, p.point);
    } catch (const std::invalid_argument& e) {
      tables[i].fail("face", e.what());
    }
    if (d > kOnFace)
      tables[i].fail("point", "expected probe '" + p.name + "' on the solid face '" + p.face +
                                  "'; it is " + format_number(d) + " m away from it");
  }
}

void check_wall_suction(const Scene& s, TomlTable& root) {
  if (s.sph.wall_suction.empty()) return;
  TomlTable t = root.table("sph");
  for (const auto& name : s.sph.wall_suction)
    if (!s.find_obstacle(name)) t.fail("wall_suction", "expected names of obstacles of this scene, got '" + name + "'");
}

void check_initial_surface(const Scene& s, TomlTable& root) {
  if (s.initial_surface.amplitude == 0) return;
  TomlTable t = root.table("initial_surface");
  if (!std::holds_alternative<FixedPaddle>(s.paddle) || !s.flume.right_wall)
    t.fail("amplitude", "expected a closed tank (paddle law 'fixed' and right_wall = true) for an "
                        "initial sloshing mode");
  if (s.initial_surface.amplitude >= 0.5 * s.flume.paddle_depth())
    t.fail("amplitude", "expected a sloshing amplitude below half the depth");
}

}  // namespace

double distance_to_face(const Scene& s, const std::string& face, const Vec2& p) {
  if (face == "bottom") return bed_distance(s.flume, p);
  if (face == "right_wall") {
    if (!s.flume.right_wall) throw std::invalid_argument("expected a face that exists: the flume has no right wall");
    const Vec2 a(s.flume.x_end(), s.flume.bed_y(s.flume.x_end()));
    return segment_distance(p, a, Vec2(s.flume.x_end(), s.flume.wall_top));
  }
  if (face == "paddle")
    return segment_distance(p, Vec2(0.0, s.flume.bed_y(0.0)), Vec2(0.0, s.flume.wall_top));
  const auto dot = face.find('.');
  const Obstacle* o = dot == std::string::npos ? nullptr : s.find_obstacle(face.substr(0, dot));
  if (o) {
    const std::string name = face.substr(dot + 1);
    for (std::size_t i = 0; i < o->face_names.size(); ++i)
      if (o->face_names[i] == name)
        return segment_distance(p, o->vertices[i], o->vertices[(i + 1) % o->vertices.size()]);
  }
  throw std::invalid_argument("expected 'bottom', 'right_wall', 'paddle' or '<obstacle>.<face>' "
                              "naming a face of an obstacle of this scene, got '" + face + "'");
}

void check_dx(const Scene& s, double dx, const std::string& where) {
  const double depth = s.flume.paddle_depth();
  if (!(dx > 0) || dx > depth / 4)
    throw InputError(s.file, 0, where,
                     "expected 0 < dx <= paddle depth / 4 = " + format_number(depth / 4) + " m, got " + format_number(dx));
}

void check_scene_geometry(const Scene& s, const toml::value& doc) {
  TomlTable root(doc, s.file, "");
  check_gauges(s, root);
  check_obstacles(s, root);
  check_probes(s, root);
  check_wall_suction(s, root);
  check_initial_surface(s, root);
  TomlTable res = root.table("resolution");
  try {
    check_dx(s, s.dx, "resolution.dx");
  } catch (const InputError& e) {
    res.fail("dx", e.expected());
  }
}

bool key_path_exists(const toml::value& doc, const std::string& dotted) {
  const toml::value* v = &doc;
  std::istringstream parts(dotted);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (v->is_table()) {
      const auto& t = v->as_table();
      auto it = t.find(part);
      if (it == t.end()) return false;
      v = &it->second;
    } else if (v->is_array()) {
      const toml::value* match = nullptr;
      for (const auto& item : v->as_array()) {
        if (!item.is_table()) continue;
        const auto& t = item.as_table();
        auto n = t.find("name");
        if (n != t.end() && n->second.is_string() && n->second.as_string().str == part) match = &item;
      }
      if (!match) return false;
      v = match;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace tf
