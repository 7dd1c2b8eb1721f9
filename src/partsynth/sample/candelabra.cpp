// Tested by tests/sample/families_test.cpp (every family's shapes and labels).
#include "partsynth/sample/candelabra.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "partsynth/sample/assembly.h"
#include "partsynth/sample/primitives.h"

namespace partsynth::sample {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPen = 0.004;  ///< depth of candles in cups and flames in candles

int arm_count(const CandelabraDesign& d) {
  return d.candle_count % 2 ? d.candle_count - 1 : d.candle_count;
}
bool has_center(const CandelabraDesign& d) { return d.candle_count % 2 == 1; }

struct Layout {
  double cone0, cone1;  ///< heights of the foot cone's bottom and top
  double stem_top;      ///< top of the straight stem
  double top;           ///< top of the centre cup (centre candle) or of the finial
  double junction;      ///< height where the arms leave the stem
  double cup_radius;
};

Layout layout(const CandelabraDesign& d) {
  Layout l;
  l.cone0 = d.foot_height;
  l.cone1 = d.foot_height + d.cone_height;
  l.stem_top = l.cone1 + d.stem_height;
  l.cup_radius = d.candle_radius * d.cup_ratio;
  l.top = has_center(d) ? l.stem_top + 0.016 + d.cup_height : l.stem_top + 0.05;
  l.junction = l.stem_top - d.arm_junction;
  return l;
}

std::vector<Vector2d> base_profile(const CandelabraDesign& d, const Layout& l) {
  const double rf = d.foot_radius, rs = d.stem_radius;
  std::vector<Vector2d> p{{rf, 0},
                          {rf, 0.6 * d.foot_height},
                          {0.92 * rf, l.cone0},
                          {d.cone_top_ratio * rs, l.cone1},
                          {rs, l.cone1 + 0.015},
                          {rs, l.stem_top}};
  if (has_center(d)) {
    const double rc = l.cup_radius, y = l.stem_top;
    p.insert(p.end(), {{0.5 * rc, y + 0.008}, {rc, y + 0.016}, {rc, l.top}});
  } else {
    const double y = l.stem_top;
    p.insert(p.end(), {{1.8 * rs, y + 0.015}, {1.1 * rs, y + 0.035}, {0, l.top}});
  }
  return p;
}

Vector3d at_azimuth(const Vector2d& q, double phi) {
  return Vector3d(q.x() * std::cos(phi), q.y(), q.x() * std::sin(phi));
}

/// Centre line of one arm in the (radius, y) half plane, from inside the stem to inside the cup.
std::vector<Vector2d> arm_path(const CandelabraDesign& d, const Layout& l, double tau, int res) {
  const double rs = d.stem_radius;
  const double cup_y = l.junction + d.arm_rise;
  const Vector2d a(rs - (0.003 + tau * tau / rs), l.junction);
  const Vector2d q0(rs + 0.006, l.junction);
  const Vector2d q3(d.arm_span, cup_y - d.cup_height / 2 - 0.012);
  const Vector2d b(d.arm_span, cup_y - d.cup_height / 4);
  const Vector2d q1 = q0 + Vector2d(0.5 * (d.arm_span - q0.x()), -d.arm_dip);
  const Vector2d q2 = q3 - Vector2d(0, std::max(0.03, 0.5 * (q3.y() - q0.y() + d.arm_dip)));
  std::vector<Vector2d> path{a};
  const int n = std::max(8, res / 2);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, s = 1 - t;
    path.push_back(s * s * s * q0 + 3 * s * s * t * q1 + 3 * s * t * t * q2 + t * t * t * q3);
  }
  path.push_back(b);
  return path;
}

Mesh flame(double radius, double height, int res) {
  const int n = std::max(6, res / 3);
  std::vector<Vector2d> prof{{0, 0}};
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / (n + 1);
    prof.emplace_back(radius * std::sin(kPi * std::pow(t, 0.7)), t * height);
  }
  prof.emplace_back(0, height);
  return lathe(prof, res);
}

Mesh translated(Mesh m, const Vector3d& t) {
  m.V.rowwise() += t.transpose();
  return m;
}

struct Section {
  Vector2d p0, p1;  ///< ends of a straight generatrix of the base lathe (radius, y)
};
constexpr double kHandleMargin = 0.01;

/// The straight stretch of the base that the handle attaches to (foot cone or stem).
Section handle_section(const CandelabraDesign& d, bool on_cone) {
  const Layout l = layout(d);
  if (on_cone)
    return {Vector2d(0.92 * d.foot_radius, l.cone0),
            Vector2d(d.cone_top_ratio * d.stem_radius, l.cone1)};
  const double upper = arm_count(d) > 0 ? l.junction - 0.03 - 0.5 * d.arm_dip : l.stem_top - 0.03;
  return {Vector2d(d.stem_radius, l.cone1 + 0.03), Vector2d(d.stem_radius, upper)};
}

/// Largest half distance between the handle's ends that fits on the section.
double handle_room(const Section& s) { return 0.5 * ((s.p1 - s.p0).norm() - 2 * kHandleMargin); }

/// The handle: a half ring (elliptic torus arc) whose ends enter the section along its normal.
Mesh make_handle(const CandelabraDesign& d, int res, double phi) {
  const Section s = handle_section(d, d.handle_on_cone);
  const double half = d.handle_size;
  const double len = (s.p1 - s.p0).norm();
  const Vector2d g = (s.p1 - s.p0) / len, n(g.y(), -g.x());
  const double lo = kHandleMargin + half, hi = len - kHandleMargin - half;
  const Vector2d mid = s.p0 + (lo + d.handle_position * (hi - lo)) * g;
  const double r_min = std::min((mid - half * g).x(), (mid + half * g).x());
  const double tau = std::min(d.handle_tube, 0.4 * r_min);
  const Vector2d c = mid - (0.003 + 0.5 * tau * tau / r_min) * n;
  const double reach = d.handle_aspect * half;
  std::vector<Vector3d> path;
  const int m = std::max(8, res / 2);
  for (int i = 0; i <= m; ++i) {
    const double a = -kPi / 2 + kPi * i / m;
    path.push_back(at_azimuth(c + half * std::sin(a) * g + reach * std::cos(a) * n, phi));
  }
  return tube(path, tau, std::max(6, res / 3));
}

}  // namespace

const std::vector<std::string>& candelabra_label_names() {
  static const std::vector<std::string> names{"base", "candle", "flame", "handle"};
  return names;
}

CandelabraDesign draw_candelabrum(Rng& r) {
  CandelabraDesign d;
  d.chamberstick = r.chance(0.25);
  if (d.chamberstick) {  // one candle on a low dish-like base, usually with a handle
    d.candle_count = 1;
    d.foot_radius = r.uniform(0.12, 0.20);
    d.foot_height = r.uniform(0.015, 0.03);
    d.cone_height = r.uniform(0.02, 0.05);
    d.cone_top_ratio = r.uniform(1.6, 2.6);
    d.stem_radius = r.uniform(0.022, 0.035);
    d.stem_height = r.uniform(0.03, 0.10);
  } else {  // a stand: foot, cone, tall stem, arms for the outer candles
    d.candle_count = 1 + r.pick({0.10, 0.15, 0.40, 0.15, 0.20});
    d.foot_radius = r.uniform(0.09, 0.14) + 0.02 * (d.candle_count - 1);
    d.foot_height = r.uniform(0.02, 0.05);
    d.cone_height = r.uniform(0.04, 0.12);
    d.cone_top_ratio = r.uniform(1.3, 2.2);
    d.stem_radius = r.uniform(0.014, 0.028);
    d.stem_height = r.uniform(0.15, 0.55);
  }
  const int n_arm = arm_count(d);
  d.candle_radius = r.uniform(0.014, 0.026);
  d.candle_height = r.uniform(0.08, 0.32);
  d.cup_ratio = r.uniform(1.5, 2.2);
  d.cup_height = r.uniform(0.012, 0.025);
  d.flame_height = r.uniform(0.035, 0.08);
  d.flame_ratio = r.uniform(0.45, 0.8);
  if (n_arm > 0) {
    d.arm_span = std::max(r.uniform(0.10, 0.16) + 0.025 * (n_arm - 2),
                          2.5 * d.candle_radius * d.cup_ratio + 0.02);
    d.arm_rise = r.uniform(0.06, 0.22);
    d.arm_dip = r.uniform(0.0, 0.06);
    d.arm_junction = r.uniform(0.03, std::min(0.2, 0.5 * d.stem_height));
    d.arm_tube = std::min(r.uniform(0.006, 0.012), 0.6 * d.stem_radius);
  }
  d.arm_azimuth = r.uniform(0.0, 2 * kPi);
  if (has_center(d) && n_arm > 0) d.center_candle_scale = r.uniform(1.0, 1.3);
  d.has_handle = r.chance(d.chamberstick ? 0.8 : 0.3);
  if (d.has_handle) {
    d.handle_on_cone = d.chamberstick || r.chance(0.5);
    d.handle_size = d.chamberstick ? r.uniform(0.03, 0.06) : r.uniform(0.03, 0.08);
    d.handle_aspect = r.uniform(0.7, 1.6);
    d.handle_tube = r.uniform(0.005, 0.010);
    d.handle_position = r.uniform(0.0, 1.0);
    // Fit the handle on the chosen stretch, else on the other one, else drop it.
    const double min_half = 0.012;
    double room = handle_room(handle_section(d, d.handle_on_cone));
    if (room < min_half) {
      d.handle_on_cone = !d.handle_on_cone;
      room = handle_room(handle_section(d, d.handle_on_cone));
    }
    if (room < min_half) {
      d.has_handle = false;
      d.handle_on_cone = false;
      d.handle_size = d.handle_aspect = d.handle_tube = d.handle_position = 0;
    } else {
      d.handle_size = std::min(d.handle_size, room);
    }
  }
  return d;
}

std::map<std::string, double> candelabrum_parameters(const CandelabraDesign& d) {
  return {{"chamberstick", d.chamberstick ? 1.0 : 0.0},
          {"candle_count", static_cast<double>(d.candle_count)},
          {"arm_count", static_cast<double>(arm_count(d))},
          {"foot_radius", d.foot_radius},
          {"foot_height", d.foot_height},
          {"cone_height", d.cone_height},
          {"cone_top_ratio", d.cone_top_ratio},
          {"stem_radius", d.stem_radius},
          {"stem_height", d.stem_height},
          {"arm_span", d.arm_span},
          {"arm_rise", d.arm_rise},
          {"arm_dip", d.arm_dip},
          {"arm_junction", d.arm_junction},
          {"arm_tube", d.arm_tube},
          {"arm_azimuth", d.arm_azimuth},
          {"cup_ratio", d.cup_ratio},
          {"cup_height", d.cup_height},
          {"candle_radius", d.candle_radius},
          {"candle_height", d.candle_height},
          {"center_candle_scale", d.center_candle_scale},
          {"flame_height", d.flame_height},
          {"flame_ratio", d.flame_ratio},
          {"has_handle", d.has_handle ? 1.0 : 0.0},
          {"handle_on_cone", d.handle_on_cone ? 1.0 : 0.0},
          {"handle_size", d.handle_size},
          {"handle_aspect", d.handle_aspect},
          {"handle_tube", d.handle_tube},
          {"handle_position", d.handle_position}};
}

Shape build_candelabrum(const CandelabraDesign& d, int res, const LabelSet& labels,
                        const std::string& name) {
  const Layout l = layout(d);
  const int n_arm = arm_count(d);
  // Base: the lathe plus, per arm, the arm tube and its cup (all one component).
  std::vector<Mesh> base{lathe(base_profile(d, l), res)};
  struct Spot {
    Vector3d p;  ///< bottom centre of the candle
    double height;
  };
  std::vector<Spot> spots;
  if (has_center(d))
    spots.push_back({Vector3d(0, l.top - kPen, 0), d.candle_height * d.center_candle_scale});
  if (n_arm > 0) {
    const std::vector<Vector2d> path2 = arm_path(d, l, d.arm_tube, res);
    const double cup_y = l.junction + d.arm_rise;
    const Mesh cup =
        superellipsoid(Vector3d(l.cup_radius, d.cup_height / 2, l.cup_radius), 0.3, 1.0, res);
    for (int k = 0; k < n_arm; ++k) {
      const double phi = d.arm_azimuth + 2 * kPi * k / n_arm;
      std::vector<Vector3d> path;
      for (const auto& q : path2) path.push_back(at_azimuth(q, phi));
      base.push_back(tube(path, d.arm_tube, std::max(6, res / 3)));
      const Vector3d c = at_azimuth(Vector2d(d.arm_span, cup_y), phi);
      base.push_back(translated(cup, c));
      spots.push_back({c + Vector3d(0, d.cup_height / 2 - kPen, 0), d.candle_height});
    }
  }
  ShapeAssembler a(labels);
  a.add_part("base", "base", base);
  for (size_t k = 0; k < spots.size(); ++k) {
    const Spot& s = spots[k];
    a.add_part("candle_" + std::to_string(k), "candle",
               translated(frustum(d.candle_radius, d.candle_radius, s.height, res), s.p));
    a.add_part("flame_" + std::to_string(k), "flame",
               translated(flame(d.candle_radius * d.flame_ratio, d.flame_height, res),
                          s.p + Vector3d(0, s.height - kPen, 0)));
  }
  if (d.has_handle) {
    const double phi = d.arm_azimuth + (n_arm > 0 ? kPi / n_arm : kPi / 2);
    a.add_part("handle", "handle", make_handle(d, res, phi));
  }
  return a.finish(name);
}

}  // namespace partsynth::sample
