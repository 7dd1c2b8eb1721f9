// Tested by tests/sample/families_test.cpp (every family's shapes and labels).
#include "partsynth/sample/chairs.h"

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

constexpr double kPen = 0.004;  ///< how deep parts are pushed into their neighbours

/// The seat's analytic surfaces (valid over its flat, non-bevelled region).
struct SeatGeom {
  double hx, hz, top, thickness, dish;
  double offset(double x, double z) const {
    return 0.5 * dish * ((x / hx) * (x / hx) + (z / hz) * (z / hz));
  }
  double top_at(double x, double z) const { return top + offset(x, z); }
  double bottom_at(double x, double z) const { return top - thickness + offset(x, z); }
};

SeatGeom seat_geom(const ChairDesign& d) {
  return {d.seat_width / 2, d.seat_depth / 2, d.seat_height, d.seat_thickness, d.seat_dish};
}

/// Half width (in x) of the seat's flat top region at distance e from its rear edge.
double flat_half_width(const ChairDesign& d, double e) {
  const double hx = d.seat_width / 2, rc = d.seat_corner_radius, rb = d.seat_bevel;
  if (e >= rc) return hx - rb;
  const double rho0 = rc - rb, dz = rc - e;
  if (dz >= rho0) return hx - rc;
  return hx - rc + std::sqrt(rho0 * rho0 - dz * dz);
}

/// Sizes shared by the back and the arms that are derived from the design.
struct BackFrame {
  double y_pivot, z_pivot;
  Vector3d up, forward;  ///< the back's local +y and +z after tilting
};

BackFrame back_frame(const ChairDesign& d) {
  const SeatGeom s = seat_geom(d);
  BackFrame f;
  f.z_pivot = -s.hz + d.back_inset + d.back_thickness / 2;
  f.y_pivot = s.top_at(0, f.z_pivot) - kPen;
  f.up = Vector3d(0, std::cos(d.back_tilt), -std::sin(d.back_tilt));
  f.forward = Vector3d(0, std::sin(d.back_tilt), std::cos(d.back_tilt));
  return f;
}

double back_corner_radius(const ChairDesign& d) { return std::min(0.45 * d.back_thickness, 0.03); }

Mesh make_seat(const ChairDesign& d, int res) {
  const SeatGeom s = seat_geom(d);
  Mesh m = rounded_box(Vector3d(s.hx, d.seat_thickness / 2, s.hz), d.seat_corner_radius,
                       d.seat_bevel, res, 1, true);
  deform(m, [&](const Vector3d& p) {
    return Vector3d(p.x(), p.y() + s.top - d.seat_thickness / 2 + s.offset(p.x(), p.z()), p.z());
  });
  return m;
}

/// A back fixed to the seat's rear face: its front face presses kPen into that face at the
/// seat's mid-thickness (the tilt pivot); it covers the upper three quarters of the seat edge.
Mesh make_back_behind(const ChairDesign& d, int res) {
  const SeatGeom s = seat_geom(d);
  const double hh = d.back_height / 2, ht = d.back_thickness / 2;
  const double y_pivot = s.top_at(0, -s.hz) - d.seat_thickness / 2;
  const double below = 0.25 * d.seat_thickness;  // back bottom below the pivot
  const double rc = back_corner_radius(d);
  Mesh m = rounded_box(Vector3d(d.back_width / 2, hh, ht), rc, 0.8 * rc, res, 4, true);
  const double c = std::cos(-d.back_tilt), sn = std::sin(-d.back_tilt);
  deform(m, [&](const Vector3d& p) {
    const double x = p.x(), y = p.y() + hh - below, z = p.z() - ht;  // front face at z = 0
    return Vector3d(x, y_pivot + c * y - sn * z, -s.hz + kPen + sn * y + c * z);
  });
  return m;
}

Mesh make_back(const ChairDesign& d, int res) {
  if (d.back_behind) return make_back_behind(d, res);
  const SeatGeom s = seat_geom(d);
  const BackFrame f = back_frame(d);
  const double hw = d.back_width / 2, hh = d.back_height / 2;
  const double rc = back_corner_radius(d);
  Mesh m = rounded_box(Vector3d(hw, hh, d.back_thickness / 2), rc, 0.8 * rc, res, 4, false);
  std::vector<int> bottom;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (m.V(i, 1) < -hh + 1e-9) bottom.push_back(i);
  const double c = std::cos(-d.back_tilt), sn = std::sin(-d.back_tilt);
  deform(m, [&](const Vector3d& p) {
    const double x = p.x(), y = p.y() + hh, z = p.z() + d.back_curve * (x / hw) * (x / hw);
    // rotate about x by -tilt (top leans towards -z), then move to the pivot
    return Vector3d(x, f.y_pivot + c * y - sn * z, f.z_pivot + sn * y + c * z);
  });
  // Let the bottom follow the (dished) seat top, kPen deep, moving along the back's own axis.
  for (int i : bottom) {
    Vector3d p = m.V.row(i).transpose();
    for (int it = 0; it < 3; ++it) {
      const double lambda = (s.top_at(p.x(), p.z()) - kPen - p.y()) / f.up.y();
      p += lambda * f.up;
    }
    m.V.row(i) = p.transpose();
  }
  return m;
}

Mesh make_arm(const ChairDesign& d, int res, double side) {
  const SeatGeom s = seat_geom(d);
  const BackFrame f = back_frame(d);
  const double rho = d.arm_radius;
  const double hw = d.back_width / 2;
  const double xa = side * (hw - rho - back_corner_radius(d) - 0.005);
  const double zf = s.hz - std::max(d.seat_corner_radius, d.seat_bevel) - rho - 0.015;
  const double y0 = s.top_at(xa, zf) - kPen;
  const double y_arm = s.top + d.arm_height;
  // The back's front face at height y_arm and x = xa.
  const double w = d.back_thickness / 2 + d.back_curve * (xa / hw) * (xa / hw);
  const double v = (y_arm - f.y_pivot - w * f.forward.y()) / f.up.y();
  const double z_front = f.z_pivot + v * f.up.z() + w * f.forward.z();
  const double z_end = z_front - (kPen + rho * std::tan(d.back_tilt) + 0.002);
  const double rbend = std::min({0.05, 0.4 * d.arm_height, 0.5 * (zf - z_end)});

  std::vector<Vector3d> path{Vector3d(xa, y0, zf)};
  const auto bend = arc(Vector3d(xa, y_arm - rbend, zf - rbend), Vector3d::UnitZ(),
                        Vector3d::UnitY(), rbend, 0, std::numbers::pi / 2, std::max(4, res / 4));
  path.insert(path.end(), bend.begin(), bend.end());
  path.emplace_back(xa, y_arm, z_end);
  return tube(path, rho, std::max(8, res / 2));
}

/// One leg from the floor to just inside the seat bottom at (xt, zt), tilted outward along `out`.
Mesh make_leg(const ChairDesign& d, int res, double xt, double zt, const Vector3d& out) {
  const SeatGeom s = seat_geom(d);
  const double r = d.leg_radius;
  const double r_eff = d.leg_square ? 1.42 * r : r;
  const double a = d.leg_splay;
  const Vector3d up(-std::sin(a) * out.x(), std::cos(a), -std::sin(a) * out.z());
  const Vector3d top(xt, s.bottom_at(xt, zt) + kPen + r_eff * std::sin(a), zt);
  const double length = top.y() / std::cos(a);
  Mesh m;
  if (d.leg_square) {
    m = rounded_box(Vector3d(r, length / 2, r), 0.3 * r, 0.15 * r, res, 2, true);
    deform(m, [&](const Vector3d& p) {
      const double y = p.y() + length / 2;
      const double k = d.leg_taper + (1 - d.leg_taper) * (y / length);
      return Vector3d(k * p.x(), y, k * p.z());
    });
  } else {
    m = lathe({Vector2d(r * d.leg_taper, 0), Vector2d(r * (1 + d.leg_taper) / 2, length / 2),
               Vector2d(r, length)},
              res);
  }
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitY(), up);
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = top - t.linear() * Vector3d(0, length, 0);
  return transformed(m, t);
}

Mesh make_pedestal(const ChairDesign& d, int res) {
  const SeatGeom s = seat_geom(d);
  const double rb = d.base_radius, hb = d.base_height, rc = d.column_radius, rp = d.plate_radius;
  const double ytop = s.bottom_at(0, 0) + kPen;
  const std::vector<Vector2d> profile{
      {rb, 0},         {rb, 0.6 * hb},     {0.85 * rb, hb},         {1.8 * rc, hb + 0.03},
      {rc, hb + 0.07}, {rc, ytop - 0.045}, {1.3 * rc, ytop - 0.03}, {rp, ytop - 0.01},
      {rp, ytop}};
  if (d.base_prongs <= 0) return lathe(profile, res);
  const int prongs = d.base_prongs;
  const int seg = prongs * ((res + prongs - 1) / prongs);  // whole number of samples per prong
  return lathe(profile, seg, [prongs](double phi, int ring) {
    if (ring > 2) return 1.0;
    const double c = 0.5 + 0.5 * std::cos(prongs * phi);
    return 0.3 + 0.7 * c * c;
  });
}

}  // namespace

const std::vector<std::string>& chair_label_names() {
  static const std::vector<std::string> names{"back", "seat", "legs", "arm"};
  return names;
}

ChairDesign draw_chair(Rng& r) {
  ChairDesign d;
  d.kind = static_cast<ChairKind>(r.pick({0.60, 0.25, 0.15}));
  double back_width_frac = 1, leg_extra = 0;
  switch (d.kind) {
    case ChairKind::four_legged:
      d.seat_width = r.uniform(0.38, 0.64);
      d.seat_depth = d.seat_width * r.uniform(0.85, 1.10);
      d.seat_thickness = r.uniform(0.04, 0.08);
      d.seat_height = r.uniform(0.40, 0.50);
      d.seat_dish = r.uniform(0.0, 0.015);
      d.seat_corner_radius = r.uniform(0.015, 0.04);
      d.leg_count = 4;
      d.leg_square = r.chance(0.4);
      d.leg_radius = r.uniform(0.018, 0.03);
      d.leg_taper = r.uniform(0.6, 1.0);
      d.leg_splay = r.chance(0.3) ? r.uniform(0.02, 0.08) : 0.0;
      leg_extra = r.uniform(0.0, 0.025);
      d.has_back = true;
      d.back_height = r.uniform(0.20, 0.80);
      d.back_thickness = r.uniform(0.025, 0.06);
      d.back_tilt = r.uniform(0.0, 0.40);
      d.back_curve = r.chance(0.4) ? r.uniform(0.005, 0.03) : 0.0;
      back_width_frac = r.uniform(0.75, 1.0);
      d.back_inset = r.uniform(0.0, 0.02);
      d.back_behind = r.chance(0.35);
      if (d.back_behind) d.back_tilt = std::min(d.back_tilt, 0.25);
      d.has_arms = !d.back_behind && r.chance(0.45);
      if (d.has_arms) {
        back_width_frac = 1.0;
        d.arm_height = r.uniform(0.17, 0.25);
        d.arm_radius = r.uniform(0.012, 0.022);
        d.back_height = std::max(d.back_height, d.arm_height + 0.08);
      }
      break;
    case ChairKind::pedestal:
      d.seat_width = r.uniform(0.42, 0.60);
      d.seat_depth = d.seat_width * r.uniform(0.90, 1.05);
      d.seat_thickness = r.uniform(0.05, 0.09);
      d.seat_height = r.uniform(0.42, 0.52);
      d.seat_dish = r.uniform(0.0, 0.012);
      d.seat_corner_radius = 0.5 * std::min(d.seat_width, d.seat_depth) * r.uniform(0.3, 0.9);
      d.leg_count = 1;
      d.column_radius = r.uniform(0.03, 0.05);
      d.base_radius = r.uniform(0.22, 0.32);
      d.base_height = r.uniform(0.025, 0.05);
      d.base_prongs = r.chance(0.5) ? 5 : 0;
      d.plate_radius = d.column_radius * r.uniform(2.0, 3.0);
      d.has_back = true;
      d.back_height = r.uniform(0.22, 0.60);
      d.back_thickness = r.uniform(0.03, 0.06);
      d.back_tilt = r.uniform(0.0, 0.35);
      d.back_curve = r.chance(0.3) ? r.uniform(0.005, 0.03) : 0.0;
      back_width_frac = r.uniform(0.80, 1.0);
      d.back_inset = r.uniform(0.02, 0.08);
      // Only squarish seats have a straight rear face wide enough to carry a back behind them.
      d.back_behind = r.chance(0.5) && d.seat_corner_radius <= 0.2 * d.seat_width;
      if (d.back_behind) d.back_tilt = std::min(d.back_tilt, 0.25);
      break;
    case ChairKind::bench:
      d.seat_width = r.uniform(1.10, 1.80);
      d.seat_depth = r.uniform(0.35, 0.50);
      d.seat_thickness = r.uniform(0.04, 0.08);
      d.seat_height = r.uniform(0.38, 0.48);
      d.seat_dish = r.uniform(0.0, 0.01);
      d.seat_corner_radius = r.uniform(0.015, 0.05);
      d.leg_count = d.seat_width > 1.6 ? 6 : 4;
      d.leg_square = r.chance(0.6);
      d.leg_radius = r.uniform(0.02, 0.035);
      d.leg_taper = r.uniform(0.8, 1.0);
      leg_extra = r.uniform(0.03, 0.12);
      d.has_back = r.chance(0.7);
      if (d.has_back) {
        d.back_height = r.uniform(0.12, 0.45);
        d.back_thickness = r.uniform(0.025, 0.05);
        d.back_tilt = r.uniform(0.0, 0.30);
        back_width_frac = r.uniform(0.90, 1.0);
        d.back_inset = r.uniform(0.0, 0.02);
        d.back_behind = r.chance(0.3);
      }
      break;
  }
  d.seat_bevel = std::min({0.012, 0.3 * d.seat_thickness, 0.8 * d.seat_corner_radius});
  if (d.leg_count > 1) {
    const double r_eff = d.leg_square ? 1.42 * d.leg_radius : d.leg_radius;
    d.leg_inset = std::max(d.seat_corner_radius, r_eff + d.seat_bevel + 0.003) + leg_extra;
  }
  if (d.has_back && d.back_behind) {
    d.back_inset = 0;
    d.back_curve = 0;  // a flat front face presses evenly against the flat rear face of the seat
    d.back_width =
        std::min(d.seat_width * back_width_frac, d.seat_width - 2 * d.seat_corner_radius - 0.01);
  } else if (d.has_back) {
    d.back_inset += d.seat_bevel + 0.003;
    const double max_width = 2 * (flat_half_width(d, d.back_inset) - 0.005);
    d.back_width = std::min(d.seat_width * back_width_frac, max_width);
  }
  return d;
}

std::map<std::string, double> chair_parameters(const ChairDesign& d) {
  const double spread_x = d.leg_count > 1 ? d.seat_width - 2 * d.leg_inset : 0.0;
  const double spread_z = d.leg_count > 1 ? d.seat_depth - 2 * d.leg_inset : 0.0;
  return {{"kind", static_cast<double>(d.kind)},
          {"seat_width", d.seat_width},
          {"seat_depth", d.seat_depth},
          {"seat_thickness", d.seat_thickness},
          {"seat_height", d.seat_height},
          {"seat_dish", d.seat_dish},
          {"seat_corner_radius", d.seat_corner_radius},
          {"seat_bevel", d.seat_bevel},
          {"has_back", d.has_back ? 1.0 : 0.0},
          {"back_width", d.back_width},
          {"back_height", d.back_height},
          {"back_thickness", d.back_thickness},
          {"back_tilt", d.back_tilt},
          {"back_curve", d.back_curve},
          {"back_behind", d.back_behind ? 1.0 : 0.0},
          {"back_inset", d.back_inset},
          {"has_arms", d.has_arms ? 1.0 : 0.0},
          {"arm_height", d.arm_height},
          {"arm_radius", d.arm_radius},
          {"leg_count", static_cast<double>(d.leg_count)},
          {"leg_square", d.leg_square ? 1.0 : 0.0},
          {"leg_radius", d.leg_radius},
          {"leg_taper", d.leg_count > 1 ? d.leg_taper : 0.0},
          {"leg_splay", d.leg_splay},
          {"leg_inset", d.leg_inset},
          {"leg_spread_x", spread_x},
          {"leg_spread_z", spread_z},
          {"column_radius", d.column_radius},
          {"base_radius", d.base_radius},
          {"base_height", d.base_height},
          {"base_prongs", static_cast<double>(d.base_prongs)},
          {"plate_radius", d.plate_radius}};
}

Shape build_chair(const ChairDesign& d, int res, const LabelSet& labels, const std::string& name) {
  ShapeAssembler a(labels);
  a.add_part("seat", "seat", make_seat(d, res));
  if (d.has_back) a.add_part("back", "back", make_back(d, res));
  if (d.has_arms) {
    a.add_part("arm_0", "arm", make_arm(d, res, +1));
    a.add_part("arm_1", "arm", make_arm(d, res, -1));
  }
  if (d.kind == ChairKind::pedestal) {
    a.add_part("pedestal", "legs", make_pedestal(d, res));
  } else {
    const double x = d.seat_width / 2 - d.leg_inset, z = d.seat_depth / 2 - d.leg_inset;
    std::vector<Vector3d> spots{{x, 0, z}, {-x, 0, z}, {-x, 0, -z}, {x, 0, -z}};
    if (d.leg_count == 6) {
      spots.emplace_back(0, 0, z);
      spots.emplace_back(0, 0, -z);
    }
    for (size_t i = 0; i < spots.size(); ++i) {
      const Vector3d& p = spots[i];
      const Vector3d out =
          Vector3d((p.x() > 0) - (p.x() < 0), 0, (p.z() > 0) - (p.z() < 0)).normalized();
      a.add_part("leg_" + std::to_string(i), "legs", make_leg(d, res, p.x(), p.z(), out));
    }
  }
  return a.finish(name);
}

}  // namespace partsynth::sample
