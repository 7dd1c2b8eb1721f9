// The collection-level structure designed into each family (docs/SAMPLE.md), measured on the
// meshes (part centroids, bounds and counts), not read back from the design parameters.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "partsynth/sample/generate.h"
#include "sample_checks.h"

using namespace partsynth;
using namespace partsynth::sample;
using namespace partsynth::sample::testing;
using Eigen::Vector3d;

namespace {

Collection make(Family f, int count, uint64_t seed = 1, int resolution = 12) {
  SampleOptions o;
  o.count = count;
  o.seed = seed;
  o.resolution = resolution;
  return generate_collection(f, o);
}

const Part* find_part(const std::vector<Part>& parts, const std::string& name) {
  for (const Part& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<const Part*> parts_labelled(const std::vector<Part>& parts, int label) {
  std::vector<const Part*> out;
  for (const Part& p : parts)
    if (p.label == label) out.push_back(&p);
  return out;
}

double horizontal(const Vector3d& d) { return std::hypot(d.x(), d.z()); }

/// The thesis's relative scale s (eq. 4.4-4.5) with AABB diagonals standing in for OBB diameters.
double bounded_scale(double p_diam, double q_diam) {
  const double so = p_diam / q_diam;
  return so > 1 ? 1 - 1 / so : so - 1;
}

}  // namespace

TEST(ChairStructure, KindsPedestalsAndLegSpread) {
  const Collection c = make(Family::chairs, 200);
  const int legs = *c.labels.find("legs"), arm = *c.labels.find("arm");
  std::map<int, int> kinds;
  int with_arms = 0, without_back = 0;
  std::vector<double> spread, width, pedestal_ratio, four_ratio, bench_ratio;
  for (int i = 0; i < 200; ++i) {
    const Shape& s = c.shapes[i];
    const auto parts = split_parts(s);
    const Part* seat = find_part(parts, "seat");
    ASSERT_NE(seat, nullptr);
    const auto leg_parts = parts_labelled(parts, legs);
    const int kind = static_cast<int>(design_parameters(Family::chairs, 1, i).at("kind"));
    ++kinds[kind];
    with_arms += !parts_labelled(parts, arm).empty();
    without_back += find_part(parts, "back") == nullptr;
    const double seat_width = seat->hi.x() - seat->lo.x();
    if (kind == 1) {  // pedestal: one large part under the seat's centre
      ASSERT_EQ(leg_parts.size(), 1u) << s.name;
      EXPECT_LT(horizontal(leg_parts[0]->centroid() - seat->centroid()), 0.02 * seat_width)
          << s.name;
      EXPECT_GT(leg_parts[0]->diagonal(), 0.8 * seat->diagonal()) << s.name;
      pedestal_ratio.push_back(leg_parts[0]->diagonal() / seat->diagonal());
    } else {
      ASSERT_TRUE(leg_parts.size() == 4 || (kind == 2 && leg_parts.size() == 6)) << s.name;
      for (const Part* p : leg_parts) {
        EXPECT_LT(p->diagonal(), seat->diagonal()) << s.name;
        (kind == 0 ? four_ratio : bench_ratio).push_back(p->diagonal() / seat->diagonal());
      }
    }
    if (kind == 0) {  // four-legged: leg spread from the legs' centroids
      double right = 0, left = 0;
      for (const Part* p : leg_parts)
        (p->centroid().x() > 0 ? right : left) += p->centroid().x() / 2;
      spread.push_back(right - left);
      width.push_back(seat_width);
    }
  }
  EXPECT_EQ(kinds.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_GE(kinds[k], 15) << "kind " << k;
  EXPECT_GT(with_arms, 10);
  EXPECT_GT(without_back, 3);  // some benches
  EXPECT_GT(pearson(spread, width), 0.8);
  // Relative leg size: pedestal > four-legged > bench (far legs are small).
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x / static_cast<double>(v.size());
    return m;
  };
  EXPECT_GT(mean(pedestal_ratio), mean(four_ratio) + 0.25);
  EXPECT_GT(mean(four_ratio), mean(bench_ratio) + 0.25);
}

TEST(ChairStructure, FarLegsAreSmallAndBacksVary) {
  // Thesis §4.3.2 features with AABB stand-ins, d = c_seat - c_legs, s = s(seat, legs)
  // (label order back < seat < legs): across the collection legs far from the seat's centre are
  // small relative to it, so d_xz and s are strongly (here positively) correlated.
  const Collection c = make(Family::chairs, 200, 3);
  const int legs = *c.labels.find("legs");
  std::vector<double> dxz, scale, back_dy, back_tilt;
  for (const Shape& s : c.shapes) {
    const auto parts = split_parts(s);
    const Part* seat = find_part(parts, "seat");
    for (const Part* p : parts_labelled(parts, legs)) {
      const double diam = (seat->hi.cwiseMax(p->hi) - seat->lo.cwiseMin(p->lo)).norm();
      dxz.push_back(horizontal(seat->center() - p->center()) / diam);
      scale.push_back(bounded_scale(seat->diagonal(), p->diagonal()));
    }
    if (const Part* back = find_part(parts, "back")) {
      const double diam = (seat->hi.cwiseMax(back->hi) - seat->lo.cwiseMin(back->lo)).norm();
      back_dy.push_back((back->center() - seat->center()).y() / diam);
      // Tilt from the back's principal axis (its height direction) in the yz plane.
      const Eigen::MatrixXd X = back->mesh.V.rowwise() - back->mesh.V.colwise().mean();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es((X.transpose() * X).eval());
      Vector3d axis = Vector3d::Zero();
      double best = -1;
      for (int k = 0; k < 3; ++k) {  // the eigenvector closest to vertical
        const Vector3d v = es.eigenvectors().col(k);
        if (std::abs(v.y()) > best) {
          best = std::abs(v.y());
          axis = v;
        }
      }
      back_tilt.push_back(std::acos(std::min(1.0, std::abs(axis.y()))));
    }
  }
  EXPECT_GT(pearson(dxz, scale), 0.6);
  const double dxz_var = std::pow(stddev(dxz), 2), s_var = std::pow(stddev(scale), 2);
  EXPECT_GT(dxz_var, 0.005);
  EXPECT_GT(s_var, 0.005);
  EXPECT_GT(std::pow(stddev(back_dy), 2), 0.004);
  EXPECT_GT(stddev(back_tilt), 0.07);  // radians
}

TEST(VaseStructure, HandlesNecksAndBases) {
  const Collection c = make(Family::vases, 300);
  const int handle = *c.labels.find("handle");
  std::set<int> handle_counts;
  std::vector<double> neck_offset, neck_height, base_offset, base_height, height;
  for (int i = 0; i < 300; ++i) {
    const Shape& s = c.shapes[i];
    const auto parts = split_parts(s);
    const auto handles = parts_labelled(parts, handle);
    handle_counts.insert(static_cast<int>(handles.size()));
    EXPECT_EQ(static_cast<double>(handles.size()),
              design_parameters(Family::vases, 1, i).at("handle_count"));
    // Handles are evenly spaced around the axis: their centroids average to the axis.
    const Part* body = find_part(parts, "body");
    ASSERT_NE(body, nullptr);
    if (handles.size() >= 2) {
      Vector3d mean = Vector3d::Zero();
      for (const Part* h : handles) mean += h->centroid() / static_cast<double>(handles.size());
      EXPECT_LT(horizontal(mean - body->centroid()), 1e-6) << s.name;
    }
    const double h = s.mesh.V.col(1).maxCoeff();
    height.push_back(h);
    if (const Part* neck = find_part(parts, "neck")) {
      neck_offset.push_back(horizontal(neck->centroid() - body->centroid()) / h);
      neck_height.push_back(neck->hi.y() - neck->lo.y());
    }
    if (const Part* base = find_part(parts, "base")) {
      base_offset.push_back(horizontal(base->centroid() - body->centroid()) / h);
      base_height.push_back(base->hi.y() - base->lo.y());
    }
  }
  EXPECT_EQ(handle_counts, (std::set<int>{0, 1, 2, 3, 4}));
  ASSERT_GT(neck_offset.size(), 100u);
  ASSERT_GT(base_offset.size(), 100u);
  // On the axis: offsets vanish (relative to the vase height) while heights vary clearly.
  EXPECT_LT(stddev(neck_offset), 0.01);
  EXPECT_LT(*std::max_element(neck_offset.begin(), neck_offset.end()), 1e-9);
  EXPECT_LT(stddev(base_offset), 0.01);
  EXPECT_GT(stddev(neck_height), 0.05);
  EXPECT_GT(stddev(base_height), 0.02);
}

TEST(CandelabraStructure, CandlesSpreadWithTheirNumber) {
  const Collection c = make(Family::candelabra, 150);
  const int candle = *c.labels.find("candle"), flame = *c.labels.find("flame");
  std::set<int> counts;
  std::vector<double> n_candles, spread, base_width;
  int handles = 0;
  for (int i = 0; i < 150; ++i) {
    const Shape& s = c.shapes[i];
    const auto parts = split_parts(s);
    const Part* base = find_part(parts, "base");
    ASSERT_NE(base, nullptr);
    const auto candles = parts_labelled(parts, candle);
    const bool stand = design_parameters(Family::candelabra, 1, i).at("chamberstick") == 0;
    ASSERT_EQ(candles.size(), parts_labelled(parts, flame).size()) << s.name;
    counts.insert(static_cast<int>(candles.size()));
    handles += find_part(parts, "handle") != nullptr;
    double far = 0;
    for (const Part* p : candles) {
      far = std::max(far, horizontal(p->centroid() - base->centroid()));
      // Each flame sits on top of its candle.
      const Part* f = find_part(parts, "flame_" + p->name.substr(7));
      ASSERT_NE(f, nullptr);
      EXPECT_GT(f->centroid().y(), p->hi.y() - 0.01) << s.name;
      EXPECT_LT(horizontal(f->centroid() - p->centroid()), 1e-6) << s.name;
    }
    if (candles.size() == 1) {
      EXPECT_LT(far, 1e-6) << s.name;  // a single candle is centred
    }
    if (!stand) continue;  // chambersticks: one candle on a wide dish
    n_candles.push_back(static_cast<double>(candles.size()));
    spread.push_back(far);
    base_width.push_back(base->hi.x() - base->lo.x());
  }
  ASSERT_GT(n_candles.size(), 80u);
  EXPECT_EQ(counts, (std::set<int>{1, 2, 3, 4, 5}));
  EXPECT_GT(handles, 20);
  // On stands more candles sit further out on a larger base.
  EXPECT_GT(pearson(n_candles, spread), 0.7);
  EXPECT_GT(pearson(n_candles, base_width), 0.7);
}

TEST(AirplaneStructure, SymmetricPlanesOfTwoKinds) {
  const Collection c = make(Family::airplanes, 60);
  const int engine = *c.labels.find("engine"), wing = *c.labels.find("wing");
  int fighters = 0;
  std::vector<double> tip_offset_fighter, tip_offset_airliner;
  for (int i = 0; i < 60; ++i) {
    const Shape& s = c.shapes[i];
    const auto parts = split_parts(s);
    const auto params = design_parameters(Family::airplanes, 1, i);
    fighters += params.at("fighter") == 1;
    const auto wings = parts_labelled(parts, wing);
    ASSERT_EQ(wings.size(), 2u);
    // Mirror images across x = 0.
    const Eigen::MatrixXd& a = wings[0]->mesh.V;
    const Eigen::MatrixXd& b = wings[1]->mesh.V;
    ASSERT_EQ(a.rows(), b.rows());
    auto sorted_rows = [](Eigen::MatrixXd m) {
      std::vector<std::array<double, 3>> rows;
      for (int r = 0; r < m.rows(); ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
      std::sort(rows.begin(), rows.end());
      return rows;
    };
    Eigen::MatrixXd b_mirrored = b;
    b_mirrored.col(0) *= -1;
    EXPECT_EQ(sorted_rows(a), sorted_rows(b_mirrored)) << s.name;
    const auto engines = parts_labelled(parts, engine);
    EXPECT_EQ(static_cast<double>(engines.size()), params.at("engine_count"));
    const double span = wings[0]->hi.x();
    for (const Part* e : engines)
      (params.at("fighter") == 1 ? tip_offset_fighter : tip_offset_airliner)
          .push_back(std::abs(e->centroid().x()) / span);
  }
  EXPECT_GT(fighters, 10);
  EXPECT_LT(fighters, 50);
  ASSERT_FALSE(tip_offset_fighter.empty());
  ASSERT_FALSE(tip_offset_airliner.empty());
  // Fighters carry missiles at or near the wing tips, airliners hang engines nearer the root.
  EXPECT_GT(*std::max_element(tip_offset_fighter.begin(), tip_offset_fighter.end()), 0.95);
  EXPECT_LT(*std::max_element(tip_offset_airliner.begin(), tip_offset_airliner.end()), 0.7);
}
