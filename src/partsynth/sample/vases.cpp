// Tested by tests/sample/families_test.cpp (every family's shapes and labels).
#include "partsynth/sample/vases.h"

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
constexpr double kPen = 0.004;  ///< depth of neck and base in the body's caps

double body_r(const VaseDesign& d, double t) {
  double b;
  if (t <= d.belly_position) {
    const double s = 1 - t / d.belly_position;
    b = d.bottom_ratio + (1 - d.bottom_ratio) * (1 - s * s);
  } else {
    const double s = (t - d.belly_position) / (1 - d.belly_position);
    b = 1 - (1 - d.top_ratio) * s * s;
  }
  return d.body_radius * b * (1 + d.wave * std::sin(2 * kPi * t));
}

double neck_r0(const VaseDesign& d) { return body_r(d, 1.0) * d.neck_bottom_ratio; }

double neck_r(const VaseDesign& d, double t) {
  const double r0 = neck_r0(d), rl = r0 * d.neck_lip_ratio;
  return (1 - t) * r0 + t * rl - d.neck_waist * std::min(r0, rl) * std::sin(kPi * t);
}

/// Vertical placement of the parts.
struct Layout {
  double body0, body1, neck0, neck1;
};

Layout layout(const VaseDesign& d) {
  Layout l;
  l.body0 = d.has_base ? d.base_height - kPen : 0.0;
  l.body1 = l.body0 + d.body_height;
  l.neck0 = l.body1 - kPen;
  l.neck1 = d.has_neck ? l.neck0 + d.neck_height : l.body1;
  return l;
}

/// A point of a profile in the (radius, y) half plane with its outward unit normal and the
/// curvature of the profile there (1 / length).
struct Attach {
  Vector2d p, n;
  double curvature = 0;
};

/// Attachment on the profile r(t), t in [0, 1], spanning `height` from y0.
template <class Profile>
Attach attach_on(const Profile& r, double y0, double height, double t) {
  const double h = 1e-4;
  const double t0 = std::max(t - h, 0.0), t1 = std::min(t + h, 1.0), tm = 0.5 * (t0 + t1);
  const double dt = (t1 - t0) * height;
  const double slope = (r(t1) - r(t0)) / dt;                             // dr/dy
  const double second = (r(t1) - 2 * r(tm) + r(t0)) / (0.25 * dt * dt);  // d2r/dy2
  const double curvature = std::abs(second) / std::pow(1 + slope * slope, 1.5);
  return {Vector2d(r(t), y0 + t * height), Vector2d(1, -slope).normalized(), curvature};
}

Attach body_attach(const VaseDesign& d, const Layout& l, double t) {
  return attach_on([&](double u) { return body_r(d, u); }, l.body0, d.body_height, t);
}

Attach neck_attach(const VaseDesign& d, const Layout& l, double t) {
  return attach_on([&](double u) { return neck_r(d, u); }, l.neck0, d.neck_height, t);
}

/// How deep a tube end of radius tau must sit under the attachment point so that its flat cap
/// stays inside the surface (which falls away by tau^2 / 2 times its curvatures), plus kPen.
double end_depth(const Attach& a, double tau) {
  return kPen + 0.5 * tau * tau * (1 / a.p.x() + a.curvature);
}

/// Largest radius of body and neck between heights y_lo and y_hi.
double max_radius(const VaseDesign& d, const Layout& l, double y_lo, double y_hi) {
  double r = 0;
  for (int i = 0; i <= 64; ++i) {
    const double y = y_lo + (y_hi - y_lo) * i / 64.0;
    if (y >= l.body0 && y <= l.body1) r = std::max(r, body_r(d, (y - l.body0) / d.body_height));
    if (d.has_neck && y >= l.neck0 && y <= l.neck1)
      r = std::max(r, neck_r(d, (y - l.neck0) / d.neck_height));
  }
  return r;
}

/// The handle's centre line in the (radius, y) half plane, from the upper to the lower attachment.
std::vector<Vector2d> handle_path(const VaseDesign& d, const Layout& l, int res, double* tube_r) {
  const Attach top =
      d.handle_on_neck ? neck_attach(d, l, d.handle_top) : body_attach(d, l, d.handle_top);
  const Attach bot = body_attach(d, l, d.handle_bottom);
  const double tau = std::min(d.handle_radius, 0.4 * std::min(top.p.x(), bot.p.x()));
  *tube_r = tau;
  const double eps = 0.008;
  const double d_top = end_depth(top, tau), d_bot = end_depth(bot, tau);
  const double r_out = max_radius(d, l, bot.p.y(), top.p.y()) + d.handle_reach;
  const Vector2d q0 = top.p + eps * top.n, q3 = bot.p + eps * bot.n;
  const double k1 = 1.33 * std::max(0.02, (r_out - q0.x()) / top.n.x());
  const double k2 = 1.33 * std::max(0.02, (r_out - q3.x()) / bot.n.x());
  const Vector2d q1 = q0 + k1 * top.n, q2 = q3 + k2 * bot.n;
  std::vector<Vector2d> path{top.p - d_top * top.n};
  const int n = std::max(8, res);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, s = 1 - t;
    path.push_back(s * s * s * q0 + 3 * s * s * t * q1 + 3 * s * t * t * q2 + t * t * t * q3);
  }
  path.push_back(bot.p - d_bot * bot.n);
  return path;
}

}  // namespace

const std::vector<std::string>& vase_label_names() {
  static const std::vector<std::string> names{"body", "neck", "base", "handle"};
  return names;
}

VaseDesign draw_vase(Rng& r) {
  VaseDesign d;
  d.cup = r.chance(0.2);
  if (d.cup) {  // short, wide, open top, no neck
    d.body_height = r.uniform(0.25, 0.45);
    d.body_radius = d.body_height * r.uniform(0.45, 0.80);
    d.bottom_ratio = r.uniform(0.65, 0.90);
    d.top_ratio = r.uniform(0.85, 1.0);
    d.belly_position = r.uniform(0.60, 0.95);
    d.wave = r.uniform(-0.03, 0.03);
  } else {
    d.body_height = r.uniform(0.30, 0.90);
    d.body_radius = std::clamp(d.body_height / (2 * r.uniform(0.30, 2.40)), 0.08, 0.45);
    d.bottom_ratio = r.uniform(0.45, 0.85);
    d.top_ratio = r.uniform(0.25, 0.60);
    d.belly_position = r.uniform(0.30, 0.70);
    d.wave = r.uniform(-0.06, 0.06);
    d.has_neck = r.chance(0.9);
  }
  if (d.has_neck) {
    d.neck_height = r.uniform(0.05, 0.35);
    d.neck_bottom_ratio = r.uniform(0.75, 0.95);
    d.neck_lip_ratio = r.uniform(0.6, 1.6);
    d.neck_waist = r.uniform(0.0, 0.4);
  }
  d.has_base = r.chance(d.cup ? 0.5 : 0.85);
  if (d.has_base) {
    d.base_height = r.uniform(0.02, 0.12);
    d.base_bottom_ratio = r.uniform(0.8, 1.4);
    d.base_top_ratio = r.uniform(0.7, 0.95);
  }
  d.handle_count = r.pick({0.3, 0.1, 0.4, 0.1, 0.1});
  if (d.handle_count > 0) {
    // Tube radius shrinks with small bodies (cups) so that handles stay in proportion.
    d.handle_radius = r.uniform(0.010, 0.022) * std::clamp(d.body_height / 0.6, 0.5, 1.0);
    d.handle_on_neck = d.has_neck && d.neck_height > 0.12 && r.chance(0.4);
    d.handle_top = d.handle_on_neck ? r.uniform(0.35, 0.75)
                   : d.cup          ? r.uniform(0.70, 0.90)
                                    : r.uniform(0.62, 0.92);
    d.handle_bottom = d.cup ? r.uniform(0.20, 0.40) : r.uniform(0.25, 0.55);
    d.handle_reach = r.uniform(0.04, 0.12);
    d.handle_azimuth = r.uniform(0.0, 2 * kPi);
  }
  return d;
}

std::map<std::string, double> vase_parameters(const VaseDesign& d) {
  const Layout l = layout(d);
  return {{"cup", d.cup ? 1.0 : 0.0},
          {"height", l.neck1},
          {"body_height", d.body_height},
          {"body_radius", d.body_radius},
          {"bottom_ratio", d.bottom_ratio},
          {"top_ratio", d.top_ratio},
          {"belly_position", d.belly_position},
          {"wave", d.wave},
          {"has_neck", d.has_neck ? 1.0 : 0.0},
          {"neck_height", d.neck_height},
          {"neck_bottom_ratio", d.neck_bottom_ratio},
          {"neck_lip_ratio", d.neck_lip_ratio},
          {"neck_waist", d.neck_waist},
          {"has_base", d.has_base ? 1.0 : 0.0},
          {"base_height", d.base_height},
          {"base_bottom_ratio", d.base_bottom_ratio},
          {"base_top_ratio", d.base_top_ratio},
          {"handle_count", static_cast<double>(d.handle_count)},
          {"handle_on_neck", d.handle_on_neck ? 1.0 : 0.0},
          {"handle_radius", d.handle_radius},
          {"handle_top", d.handle_top},
          {"handle_bottom", d.handle_bottom},
          {"handle_reach", d.handle_reach},
          {"handle_azimuth", d.handle_azimuth}};
}

Shape build_vase(const VaseDesign& d, int res, const LabelSet& labels, const std::string& name) {
  const Layout l = layout(d);
  ShapeAssembler a(labels);
  {
    const int n = std::max(8, res);
    std::vector<Vector2d> prof;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      prof.emplace_back(body_r(d, t), l.body0 + t * d.body_height);
    }
    a.add_part("body", "body", lathe(prof, res));
  }
  if (d.has_neck) {
    const int n = std::max(4, res / 3);
    std::vector<Vector2d> prof;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      prof.emplace_back(neck_r(d, t), l.neck0 + t * d.neck_height);
    }
    a.add_part("neck", "neck", lathe(prof, res));
  }
  if (d.has_base) {
    const double rb = d.body_radius * d.bottom_ratio;  // body radius at its bottom
    const double r_bot = rb * d.base_bottom_ratio, r_top = rb * d.base_top_ratio;
    a.add_part("base", "base",
               lathe({Vector2d(r_bot, 0), Vector2d(r_bot, 0.35 * d.base_height),
                      Vector2d(r_top, d.base_height)},
                     res));
  }
  if (d.handle_count > 0) {
    double tau = 0;
    const std::vector<Vector2d> path2 = handle_path(d, l, res, &tau);
    for (int k = 0; k < d.handle_count; ++k) {
      const double phi = d.handle_azimuth + 2 * kPi * k / d.handle_count;
      std::vector<Vector3d> path;
      path.reserve(path2.size());
      for (const auto& q : path2)
        path.emplace_back(q.x() * std::cos(phi), q.y(), q.x() * std::sin(phi));
      a.add_part("handle_" + std::to_string(k), "handle", tube(path, tau, std::max(8, res / 2)));
    }
  }
  return a.finish(name);
}

}  // namespace partsynth::sample
