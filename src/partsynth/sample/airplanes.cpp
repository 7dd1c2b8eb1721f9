// Tested by tests/sample/families_test.cpp (every family's shapes and labels).
#include "partsynth/sample/airplanes.h"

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
constexpr double kPen = 0.004;   ///< depth of wings, stabilizers, engines and wheels in their host
constexpr double kLength = 1.0;  ///< fuselage length

/// The fuselage generatrix: (radius, z) stations from the tail end to the nose tip, and the
/// radius of the lathed mesh at any z (piecewise linear between stations, like the mesh).
struct Fuselage {
  std::vector<Vector2d> stations;

  double radius_at(double z) const {
    if (z <= stations.front().y()) return stations.front().x();
    for (size_t i = 1; i < stations.size(); ++i)
      if (z <= stations[i].y()) {
        const double t = (z - stations[i - 1].y()) / (stations[i].y() - stations[i - 1].y());
        return (1 - t) * stations[i - 1].x() + t * stations[i].x();
      }
    return 0;
  }
};

Fuselage fuselage(const AirplaneDesign& d, int res) {
  const double R = d.fuselage_radius, Lt = d.tail_length, Ln = d.nose_length;
  const double tr = d.tail_ratio, e = d.fighter ? 0.8 : 0.5;
  Fuselage f;
  const int nt = std::max(4, res / 4), nn = std::max(4, res / 3), nm = 2;
  for (int i = 0; i <= nt; ++i) {
    const double u = static_cast<double>(i) / nt;
    f.stations.emplace_back(R * (tr + (1 - tr) * (1 - (1 - u) * (1 - u))), -kLength / 2 + u * Lt);
  }
  const double mid0 = -kLength / 2 + Lt, mid1 = kLength / 2 - Ln;
  for (int k = 1; k <= nm; ++k) f.stations.emplace_back(R, mid0 + (mid1 - mid0) * k / nm);
  for (int i = 1; i <= nn; ++i) {
    const double v = i == nn ? 1.0 : std::sin(kPi / 2 * i / nn);  // denser towards the tip
    const double u = 1 - v;
    const double r = i == nn ? 0.0 : R * std::pow(1 - (1 - u) * (1 - u), e);
    f.stations.emplace_back(r, mid1 + v * Ln);
  }
  return f;
}

Mesh fuselage_mesh(const Fuselage& f, int res) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = Eigen::AngleAxisd(kPi / 2, Vector3d::UnitX()).toRotationMatrix();  // lathe y -> z
  return transformed(lathe(f.stations, res), t);
}

int airfoil_points(int res) { return std::max(6, res / 2); }

/// Leading edge and chord of the wing at span station s (distance from the axis).
struct WingStation {
  Vector3d le;
  double chord;
};

WingStation wing_station(const AirplaneDesign& d, double s) {
  const double chord = d.wing_root_chord * (1 - (1 - d.wing_taper) * s / d.wing_span);
  return {Vector3d(s, d.wing_height + s * std::tan(d.wing_dihedral),
                   d.wing_root_le - s * std::tan(d.wing_sweep)),
          chord};
}

Ring wing_ring(const AirplaneDesign& d, double s, int res) {
  const WingStation w = wing_station(d, s);
  return airfoil_ring(w.le, -Vector3d::UnitZ(), Vector3d::UnitY(), w.chord, d.wing_thickness,
                      airfoil_points(res));
}

/// Push a root ring laterally (x) onto the fuselage surface, kPen deep.
void conform_x(Ring& ring, const Fuselage& f) {
  for (auto& p : ring) {
    const double r = f.radius_at(p.z()) - kPen;
    p.x() = std::sqrt(std::max(r * r - p.y() * p.y(), 1e-8));
  }
}

/// Push a root ring up (y) onto the fuselage's upper surface, kPen deep.
void conform_y(Ring& ring, const Fuselage& f) {
  for (auto& p : ring) {
    const double r = f.radius_at(p.z()) - kPen;
    p.y() = std::sqrt(std::max(r * r - p.x() * p.x(), 1e-8));
  }
}

std::vector<double> engine_stations(const AirplaneDesign& d) {
  std::vector<double> s;
  if (d.fighter) {
    if (d.engine_count == 4) s.push_back(d.engine_station_outer * d.wing_span);
  } else {
    if (d.engine_count >= 2) s.push_back(d.engine_station_inner * d.wing_span);
    if (d.engine_count == 4) s.push_back(d.engine_station_outer * d.wing_span);
  }
  return s;
}

Mesh right_wing(const AirplaneDesign& d, const Fuselage& f, int res) {
  std::vector<double> stations{0.0};
  for (double s : engine_stations(d)) stations.push_back(s);
  if (stations.size() == 1) stations.push_back(0.5 * d.wing_span);
  stations.push_back(d.wing_span);
  std::sort(stations.begin(), stations.end());
  std::vector<Ring> rings;
  for (double s : stations) rings.push_back(wing_ring(d, s, res));
  conform_x(rings.front(), f);
  return loft(rings);
}

Mesh right_hstab(const AirplaneDesign& d, const Fuselage& f, int res) {
  std::vector<Ring> rings;
  for (double s : {0.0, d.hstab_span}) {
    const double chord = d.hstab_root_chord * (1 - (1 - d.hstab_taper) * s / d.hstab_span);
    rings.push_back(airfoil_ring(Vector3d(s, 0, d.hstab_root_le - s * std::tan(d.hstab_sweep)),
                                 -Vector3d::UnitZ(), Vector3d::UnitY(), chord, 0.10,
                                 airfoil_points(res)));
  }
  conform_x(rings.front(), f);
  return loft(rings);
}

Mesh fin(const AirplaneDesign& d, const Fuselage& f, int res, double x) {
  std::vector<Ring> rings;
  for (double s : {0.0, d.fin_height}) {
    const double chord = d.fin_root_chord * (1 - (1 - d.fin_taper) * s / d.fin_height);
    rings.push_back(airfoil_ring(Vector3d(x, s, d.fin_root_le - s * std::tan(d.fin_sweep)),
                                 -Vector3d::UnitZ(), Vector3d::UnitX(), chord, 0.10,
                                 airfoil_points(res)));
  }
  conform_y(rings.front(), f);
  return loft(rings);
}

Mesh mirrored(const Mesh& m) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  return transformed(m, t);
}

/// Lathe along z, `prof` given as (radius, z from the back end), placed with its back at `back`.
Mesh along_z(const std::vector<Vector2d>& prof, const Vector3d& back, int res) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = Eigen::AngleAxisd(kPi / 2, Vector3d::UnitX()).toRotationMatrix();
  t.translation() = back;
  return transformed(lathe(prof, res), t);
}

/// Engine (nacelle or missile) hanging under the wing at station s, touching its lower surface.
Mesh under_wing_engine(const AirplaneDesign& d, double s, int res) {
  const WingStation w = wing_station(d, s);
  double y_low = w.le.y();
  for (const auto& p : wing_ring(d, s, res)) y_low = std::min(y_low, p.y());
  const double re = d.engine_radius, len = d.engine_length;
  const double z_thick = w.le.z() - 0.3 * w.chord;  // the airfoil's thickest station
  const Vector3d back(s, y_low + kPen - re, z_thick - (1 - d.engine_forward) * len);
  if (d.fighter)  // missile: pointed front
    return along_z({{re, 0}, {re, 0.85 * len}, {0, len}}, back, res);
  return along_z({{0.62 * re, 0}, {re, 0.35 * len}, {re, 0.8 * len}, {0.88 * re, len}}, back, res);
}

/// Missile on the right wing tip, touching the tip section.
Mesh tip_missile(const AirplaneDesign& d, int res) {
  const WingStation w = wing_station(d, d.wing_span);
  const double re = d.engine_radius, len = d.engine_length;
  const Vector3d back(d.wing_span + re - kPen, w.le.y(), w.le.z() - 0.5 * w.chord - 0.5 * len);
  return along_z({{re, 0}, {re, 0.85 * len}, {0, len}}, back, res);
}

/// Wheel (axle along x) centred at lateral position x and station z, its top kPen inside the
/// fuselage's lower surface.
Mesh wheel(const AirplaneDesign& d, const Fuselage& f, int res, double x, double z) {
  const double rw = d.wheel_radius, w = d.wheel_width;
  const double xi = std::max(0.0, std::abs(x) - w / 2);
  const double r = f.radius_at(z);
  const double y_bottom = -std::sqrt(std::max(r * r - xi * xi, 0.0));
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = Eigen::AngleAxisd(-kPi / 2, Vector3d::UnitZ()).toRotationMatrix();  // y -> x
  t.translation() = Vector3d(x - w / 2, y_bottom + kPen - rw, z);
  return transformed(frustum(rw, rw, w, res), t);
}

}  // namespace

const std::vector<std::string>& airplane_label_names() {
  static const std::vector<std::string> names{"fuselage", "wing", "stabilizer", "engine", "wheel"};
  return names;
}

AirplaneDesign draw_airplane(Rng& r) {
  AirplaneDesign d;
  d.fighter = r.chance(0.4);
  double position = 0, hstab_frac = 0;
  if (!d.fighter) {
    d.fuselage_radius = r.uniform(0.05, 0.075);
    d.nose_length = r.uniform(0.10, 0.16);
    d.tail_length = r.uniform(0.22, 0.32);
    d.tail_ratio = r.uniform(0.25, 0.40);
    d.wing_span = r.uniform(0.40, 0.65);
    d.wing_root_chord = r.uniform(0.14, 0.22);
    d.wing_taper = r.uniform(0.25, 0.45);
    d.wing_sweep = r.uniform(0.35, 0.60);
    d.wing_dihedral = r.uniform(0.03, 0.12);
    d.wing_thickness = r.uniform(0.10, 0.14);
    position = r.uniform(0.36, 0.46);
    d.wing_height = d.fuselage_radius * r.uniform(-0.5, -0.1);
    hstab_frac = r.uniform(0.28, 0.38);
    d.hstab_root_chord = r.uniform(0.09, 0.14);
    d.hstab_taper = r.uniform(0.4, 0.7);
    d.hstab_sweep = r.uniform(0.4, 0.7);
    d.fin_count = 1;
    d.fin_height = d.fuselage_radius + r.uniform(0.08, 0.16);
    d.fin_root_chord = r.uniform(0.10, 0.18);
    d.fin_taper = r.uniform(0.3, 0.6);
    d.fin_sweep = r.uniform(0.5, 0.9);
    d.engine_count = 2 * r.pick({0.1, 0.6, 0.3});
    if (d.engine_count > 0) {
      d.engine_radius = r.uniform(0.02, 0.035);
      d.engine_length = r.uniform(0.12, 0.20);
      d.engine_forward = r.uniform(0.45, 0.75);
      if (d.engine_count == 2) {
        d.engine_station_inner = r.uniform(0.28, 0.40);
      } else {
        d.engine_station_inner = r.uniform(0.22, 0.30);
        d.engine_station_outer = r.uniform(0.50, 0.62);
      }
    }
    d.wheel_count = r.pick({0.10, 0.05, 0.15, 0.70});
    if (d.wheel_count > 0) {
      d.wheel_radius = r.uniform(0.020, 0.032);
      d.wheel_width = r.uniform(0.012, 0.020);
      d.wheel_track = r.uniform(0.35, 0.60);
    }
  } else {
    d.fuselage_radius = r.uniform(0.035, 0.055);
    d.nose_length = r.uniform(0.20, 0.28);
    d.tail_length = r.uniform(0.15, 0.22);
    d.tail_ratio = r.uniform(0.30, 0.45);
    d.wing_span = r.uniform(0.20, 0.32);
    d.wing_root_chord = r.uniform(0.30, 0.42);
    d.wing_taper = r.uniform(0.15, 0.30);
    d.wing_sweep = r.uniform(0.6, 1.0);
    d.wing_dihedral = r.uniform(-0.08, 0.02);
    d.wing_thickness = r.uniform(0.04, 0.07);
    position = r.uniform(0.38, 0.50);
    d.wing_height = d.fuselage_radius * r.uniform(-0.3, 0.2);
    hstab_frac = r.uniform(0.45, 0.65);
    d.hstab_root_chord = r.uniform(0.08, 0.13);
    d.hstab_taper = r.uniform(0.3, 0.5);
    d.hstab_sweep = r.uniform(0.5, 0.8);
    d.fin_count = r.chance(0.4) ? 2 : 1;
    d.fin_height = d.fuselage_radius + r.uniform(0.07, 0.13);
    d.fin_root_chord = r.uniform(0.10, 0.16);
    d.fin_taper = r.uniform(0.3, 0.5);
    d.fin_sweep = r.uniform(0.6, 1.0);
    if (d.fin_count == 2) d.fin_spacing = 0.3 * d.fuselage_radius;
    d.engine_count = 2 * r.pick({0.4, 0.4, 0.2});
    if (d.engine_count > 0) {
      d.engine_radius = r.uniform(0.008, 0.014);
      d.engine_length = r.uniform(0.22, 0.35);
      d.engine_forward = r.uniform(0.45, 0.75);
      d.engine_station_inner = 1.0;  // the tips
      if (d.engine_count == 4) d.engine_station_outer = r.uniform(0.45, 0.60);
    }
    d.wheel_count = r.pick({0.5, 0.0, 0.1, 0.4});
    if (d.wheel_count > 0) {
      d.wheel_radius = r.uniform(0.015, 0.022);
      d.wheel_width = r.uniform(0.010, 0.015);
      d.wheel_track = r.uniform(0.30, 0.50);
    }
  }
  // Keep the wing root on the fuselage's cylinder or the thick front of its tail cone.
  const double tail0 = -kLength / 2, tail1 = tail0 + d.tail_length;
  d.wing_root_le = std::min(kLength / 2 - position * kLength, kLength / 2 - d.nose_length - 0.01);
  d.wing_root_chord = std::min(d.wing_root_chord, d.wing_root_le - (tail0 + 0.5 * d.tail_length));
  // Tail surfaces: root trailing edges on the thicker part of the tail cone.
  const double tail_te = tail0 + 0.35 * d.tail_length;
  d.hstab_span = std::max(hstab_frac * d.wing_span, d.fuselage_radius + 0.06);
  d.hstab_root_le = tail_te + d.hstab_root_chord + r.uniform(0.0, 0.03);
  d.fin_root_le = tail_te + d.fin_root_chord + r.uniform(0.0, 0.03);
  // Keep the wing's trailing edge 0.02 ahead of the stabilizer's leading edge wherever both
  // exist (at the root and at the stabilizer's tip; both edges are straight): shorten the chord.
  const double s1 = std::min(d.wing_span, d.hstab_span);
  const double gap = 0.02;
  const double cap_root = d.wing_root_le - (d.hstab_root_le + gap);
  const double cap_tip = (d.wing_root_le - s1 * std::tan(d.wing_sweep) -
                          (d.hstab_root_le - s1 * std::tan(d.hstab_sweep)) - gap) /
                         (1 - (1 - d.wing_taper) * s1 / d.wing_span);
  d.wing_root_chord = std::min({d.wing_root_chord, cap_root, cap_tip});
  (void)tail1;
  return d;
}

std::map<std::string, double> airplane_parameters(const AirplaneDesign& d) {
  return {{"fighter", d.fighter ? 1.0 : 0.0},
          {"fuselage_radius", d.fuselage_radius},
          {"nose_length", d.nose_length},
          {"tail_length", d.tail_length},
          {"tail_ratio", d.tail_ratio},
          {"wing_span", d.wing_span},
          {"wing_root_chord", d.wing_root_chord},
          {"wing_taper", d.wing_taper},
          {"wing_sweep", d.wing_sweep},
          {"wing_dihedral", d.wing_dihedral},
          {"wing_thickness", d.wing_thickness},
          {"wing_root_le", d.wing_root_le},
          {"wing_height", d.wing_height},
          {"hstab_span", d.hstab_span},
          {"hstab_root_chord", d.hstab_root_chord},
          {"hstab_taper", d.hstab_taper},
          {"hstab_sweep", d.hstab_sweep},
          {"hstab_root_le", d.hstab_root_le},
          {"fin_count", static_cast<double>(d.fin_count)},
          {"fin_height", d.fin_height},
          {"fin_root_chord", d.fin_root_chord},
          {"fin_taper", d.fin_taper},
          {"fin_sweep", d.fin_sweep},
          {"fin_root_le", d.fin_root_le},
          {"fin_spacing", d.fin_spacing},
          {"engine_count", static_cast<double>(d.engine_count)},
          {"engine_radius", d.engine_radius},
          {"engine_length", d.engine_length},
          {"engine_station_inner", d.engine_station_inner},
          {"engine_station_outer", d.engine_station_outer},
          {"engine_forward", d.engine_forward},
          {"wheel_count", static_cast<double>(d.wheel_count)},
          {"wheel_radius", d.wheel_radius},
          {"wheel_width", d.wheel_width},
          {"wheel_track", d.wheel_track}};
}

Shape build_airplane(const AirplaneDesign& d, int res, const LabelSet& labels,
                     const std::string& name) {
  const Fuselage f = fuselage(d, res);
  ShapeAssembler a(labels);
  a.add_part("fuselage", "fuselage", fuselage_mesh(f, res));
  const Mesh wing = right_wing(d, f, res);
  a.add_part("wing_0", "wing", wing);
  a.add_part("wing_1", "wing", mirrored(wing));
  const Mesh hstab = right_hstab(d, f, res);
  a.add_part("stabilizer_0", "stabilizer", hstab);
  a.add_part("stabilizer_1", "stabilizer", mirrored(hstab));
  if (d.fin_count == 2) {
    const Mesh fin_r = fin(d, f, res, d.fin_spacing);
    a.add_part("stabilizer_2", "stabilizer", fin_r);
    a.add_part("stabilizer_3", "stabilizer", mirrored(fin_r));
  } else {
    a.add_part("stabilizer_2", "stabilizer", fin(d, f, res, 0.0));
  }
  int e = 0;
  auto add_pair = [&](const Mesh& m) {
    a.add_part("engine_" + std::to_string(e++), "engine", m);
    a.add_part("engine_" + std::to_string(e++), "engine", mirrored(m));
  };
  if (d.fighter) {
    if (d.engine_count >= 2) add_pair(tip_missile(d, res));
    if (d.engine_count == 4)
      add_pair(under_wing_engine(d, d.engine_station_outer * d.wing_span, res));
  } else {
    if (d.engine_count >= 2)
      add_pair(under_wing_engine(d, d.engine_station_inner * d.wing_span, res));
    if (d.engine_count == 4)
      add_pair(under_wing_engine(d, d.engine_station_outer * d.wing_span, res));
  }
  const double z_main = d.wing_root_le - 0.55 * d.wing_root_chord;
  const double z_nose = kLength / 2 - d.nose_length - 0.04;
  const double x_main = d.wheel_track * d.fuselage_radius;
  std::vector<Vector3d> wheels;
  if (d.wheel_count == 1) wheels.emplace_back(0, 0, z_main);
  if (d.wheel_count == 3) wheels.emplace_back(0, 0, z_nose);
  if (d.wheel_count >= 2) {
    wheels.emplace_back(x_main, 0, z_main);
    wheels.emplace_back(-x_main, 0, z_main);
  }
  for (size_t i = 0; i < wheels.size(); ++i)
    a.add_part("wheel_" + std::to_string(i), "wheel",
               wheel(d, f, res, wheels[i].x(), wheels[i].z()));
  return a.finish(name);
}

}  // namespace partsynth::sample
