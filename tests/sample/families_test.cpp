// Geometric validity of every generated family: closed outward parts, labels, ground contact,
// documented size ranges and part contacts (docs/SAMPLE.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "partsynth/sample/generate.h"
#include "sample_checks.h"

using namespace partsynth;
using namespace partsynth::sample;
using namespace partsynth::sample::testing;

namespace {

constexpr int kShapes = 36;

struct Range {
  double lo, hi;
};
/// Documented bounding-box extents (x, y, z) per family (docs/SAMPLE.md).
std::array<Range, 3> documented_extents(Family f) {
  switch (f) {
    case Family::chairs:
      return {{{0.35, 1.85}, {0.35, 1.35}, {0.30, 1.05}}};
    case Family::vases:
      return {{{0.14, 1.30}, {0.24, 1.40}, {0.14, 1.30}}};
    case Family::candelabra:
      return {{{0.17, 0.60}, {0.20, 1.30}, {0.17, 0.60}}};
    case Family::airplanes:
      return {{{0.38, 1.35}, {0.13, 0.40}, {1.00, 1.20}}};
  }
  return {};
}

/// Prefix of the component names allowed for each label (component "leg_2" has label "legs").
std::map<std::string, std::set<std::string>> allowed_names(Family f) {
  switch (f) {
    case Family::chairs:
      return {{"back", {"back"}},
              {"seat", {"seat"}},
              {"legs", {"leg_", "pedestal"}},
              {"arm", {"arm_"}}};
    case Family::vases:
      return {{"body", {"body"}}, {"neck", {"neck"}}, {"base", {"base"}}, {"handle", {"handle_"}}};
    case Family::candelabra:
      return {{"base", {"base"}},
              {"candle", {"candle_"}},
              {"flame", {"flame_"}},
              {"handle", {"handle"}}};
    case Family::airplanes:
      return {{"fuselage", {"fuselage"}},
              {"wing", {"wing_"}},
              {"stabilizer", {"stabilizer_"}},
              {"engine", {"engine_"}},
              {"wheel", {"wheel_"}}};
  }
  return {};
}

/// The part pairs (by component name) that the design makes touch.
std::vector<std::pair<std::string, std::string>> designed_contacts(
    Family f, const std::vector<Part>& parts, const std::map<std::string, double>& params) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Part& p : parts) {
    const std::string& n = p.name;
    switch (f) {
      case Family::chairs:
        if (n == "back" || n == "pedestal" || starts_with(n, "leg_")) pairs.emplace_back(n, "seat");
        if (starts_with(n, "arm_")) {
          pairs.emplace_back(n, "seat");
          pairs.emplace_back(n, "back");
        }
        break;
      case Family::vases:
        if (n == "neck" || n == "base" || starts_with(n, "handle_")) pairs.emplace_back(n, "body");
        if (starts_with(n, "handle_") && params.at("handle_on_neck") == 1)
          pairs.emplace_back(n, "neck");
        break;
      case Family::candelabra:
        if (starts_with(n, "candle_") || n == "handle") pairs.emplace_back(n, "base");
        if (starts_with(n, "flame_")) pairs.emplace_back(n, "candle_" + n.substr(6));
        break;
      case Family::airplanes:
        if (n != "fuselage" && !starts_with(n, "engine_")) pairs.emplace_back(n, "fuselage");
        if (starts_with(n, "engine_"))
          pairs.emplace_back(n, "wing_" + std::to_string(std::stoi(n.substr(7)) % 2));
        break;
    }
  }
  return pairs;
}

class FamilyTest : public ::testing::TestWithParam<Family> {
 protected:
  void SetUp() override {
    SampleOptions o;
    o.count = kShapes;
    o.seed = 2024;
    collection_ = generate_collection(GetParam(), o);
  }
  Collection collection_;
};

std::string family_param_name(const ::testing::TestParamInfo<Family>& info) {
  return family_name(info.param);
}

}  // namespace

TEST_P(FamilyTest, EveryPartIsAClosedOutwardLabelledComponent) {
  const auto allowed = allowed_names(GetParam());
  std::set<std::string> labels_seen;
  for (const Shape& s : collection_.shapes) {
    ASSERT_EQ(s.labels.size(), s.num_faces());
    ASSERT_EQ(s.components.size(), s.num_faces());
    ASSERT_TRUE(s.fully_labeled()) << s.name;
    ASSERT_LT(s.labels.maxCoeff(), collection_.labels.size()) << s.name;
    ASSERT_EQ(static_cast<int>(s.component_names.size()), s.num_components()) << s.name;
    std::set<std::string> names;
    for (const Part& p : split_parts(s)) {
      SCOPED_TRACE(s.name + " " + p.name);
      EXPECT_TRUE(names.insert(p.name).second) << "duplicate component name";
      ASSERT_GT(p.mesh.num_faces(), 0);
      EXPECT_TRUE(closed_and_oriented(p.mesh));
      EXPECT_GT(min_face_area(p.mesh), 1e-10);
      EXPECT_GT(volume(p.mesh), 0);
      EXPECT_TRUE(p.one_label);
      const std::string& label = collection_.labels.names[p.label];
      labels_seen.insert(label);
      ASSERT_TRUE(allowed.count(label)) << label;
      bool ok = false;
      for (const auto& prefix : allowed.at(label)) ok |= starts_with(p.name, prefix);
      EXPECT_TRUE(ok) << "component " << p.name << " labelled " << label;
    }
  }
  // Every label but the optional ones shows up in a few dozen shapes.
  for (const auto& [label, prefixes] : allowed) EXPECT_TRUE(labels_seen.count(label)) << label;
}

TEST_P(FamilyTest, StandsOnTheGroundWithDocumentedExtents) {
  const auto ext = documented_extents(GetParam());
  for (const Shape& s : collection_.shapes) {
    const Eigen::Vector3d lo = s.mesh.V.colwise().minCoeff(), hi = s.mesh.V.colwise().maxCoeff();
    EXPECT_EQ(lo.y(), 0.0) << s.name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(hi[k] - lo[k], ext[k].lo) << s.name << " axis " << k;
      EXPECT_LE(hi[k] - lo[k], ext[k].hi) << s.name << " axis " << k;
    }
  }
}

TEST_P(FamilyTest, DesignedNeighboursTouchAndNothingSinksDeep) {
  int checked = 0;
  for (int i = 0; i < static_cast<int>(collection_.shapes.size()); ++i) {
    const Shape& s = collection_.shapes[i];
    const auto parts = split_parts(s);
    const double size = (s.mesh.V.colwise().maxCoeff() - s.mesh.V.colwise().minCoeff()).maxCoeff();
    std::map<std::string, const Part*> by_name;
    for (const Part& p : parts) by_name[p.name] = &p;
    for (const auto& [a, b] :
         designed_contacts(GetParam(), parts, design_parameters(GetParam(), 2024, i))) {
      ASSERT_TRUE(by_name.count(a) && by_name.count(b)) << s.name << " " << a << "-" << b;
      const Contact c = contact(*by_name[a], *by_name[b], 0.02 * size);
      EXPECT_LE(c.gap, 0.005 * size) << s.name << " " << a << " does not touch " << b;
      ++checked;
    }
    // Touching parts (designed or not) interpenetrate at most 2% of the shape's size.
    for (size_t a = 0; a < parts.size(); ++a)
      for (size_t b = a + 1; b < parts.size(); ++b) {
        const Part &p = parts[a], &q = parts[b];
        if (((p.hi.array() < q.lo.array()) || (q.hi.array() < p.lo.array())).any()) continue;
        // Penetration depth: the shallower of the two directions (a thin tube entering a wall
        // has wall vertices deep inside the tube, but the tube itself is only shallowly inside).
        const double depth =
            std::min(contact(p, q, 0.0).depth_into_second, contact(q, p, 0.0).depth_into_second);
        EXPECT_LE(depth, 0.02 * size) << s.name << " " << p.name << " and " << q.name;
      }
  }
  EXPECT_GT(checked, kShapes);  // more than one designed contact per shape on average
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, FamilyTest,
                         ::testing::Values(Family::chairs, Family::vases, Family::candelabra,
                                           Family::airplanes),
                         family_param_name);
