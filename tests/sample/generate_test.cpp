#include "partsynth/sample/generate.h"

#include <gtest/gtest.h>

#include <cstring>

#include "partsynth/core/error.h"

using namespace partsynth;
using namespace partsynth::sample;

namespace {
bool bitwise_equal(const Mesh& a, const Mesh& b) {
  return a.V.rows() == b.V.rows() && a.F.rows() == b.F.rows() &&
         std::memcmp(a.V.data(), b.V.data(), sizeof(double) * a.V.size()) == 0 &&
         std::memcmp(a.F.data(), b.F.data(), sizeof(int) * a.F.size()) == 0;
}
}  // namespace

TEST(Families, NamesCountsAndLabelOrders) {
  for (Family f : all_families()) EXPECT_EQ(parse_family(family_name(f)), f);
  EXPECT_EQ(parse_family("chairs"), Family::chairs);
  EXPECT_EQ(parse_family("airplanes"), Family::airplanes);
  EXPECT_FALSE(parse_family("chair").has_value());
  EXPECT_FALSE(parse_family("").has_value());
  EXPECT_EQ(default_count(Family::chairs), 400);
  EXPECT_EQ(default_count(Family::vases), 300);
  EXPECT_EQ(default_count(Family::candelabra), 28);
  EXPECT_EQ(default_count(Family::airplanes), 15);
  using V = std::vector<std::string>;
  EXPECT_EQ(family_labels(Family::chairs).names, (V{"back", "seat", "legs", "arm"}));
  EXPECT_EQ(family_labels(Family::vases).names, (V{"body", "neck", "base", "handle"}));
  EXPECT_EQ(family_labels(Family::candelabra).names, (V{"base", "candle", "flame", "handle"}));
  EXPECT_EQ(family_labels(Family::airplanes).names,
            (V{"fuselage", "wing", "stabilizer", "engine", "wheel"}));
  for (Family f : all_families()) {
    const LabelSet l = family_labels(f);
    EXPECT_EQ(l.colors.size(), l.names.size());
  }
  EXPECT_EQ(shape_name(Family::vases, 7), "vases_0007");
  EXPECT_EQ(shape_name(Family::chairs, 12345), "chairs_12345");
}

TEST(Determinism, SameSeedAndIndexGiveBitIdenticalShapes) {
  for (Family f : all_families()) {
    const LabelSet labels = family_labels(f);
    for (int i : {0, 3, 11}) {
      const Shape a = generate_shape(f, 5, i, 24, labels);
      const Shape b = generate_shape(f, 5, i, 24, labels);
      EXPECT_TRUE(bitwise_equal(a.mesh, b.mesh)) << family_name(f) << " " << i;
      EXPECT_EQ(a.labels, b.labels);
      EXPECT_EQ(a.components, b.components);
      EXPECT_EQ(a.component_names, b.component_names);
      EXPECT_EQ(design_parameters(f, 5, i), design_parameters(f, 5, i));
      // Another seed or another index is another shape.
      EXPECT_FALSE(bitwise_equal(a.mesh, generate_shape(f, 6, i, 24, labels).mesh));
      EXPECT_FALSE(bitwise_equal(a.mesh, generate_shape(f, 5, i + 1, 24, labels).mesh));
      EXPECT_NE(design_parameters(f, 5, i), design_parameters(f, 6, i));
    }
  }
}

TEST(Determinism, CollectionHoldsTheSequenceOfShapes) {
  SampleOptions o;
  o.count = 6;
  o.seed = 9;
  const Collection c = generate_collection(Family::vases, o);
  EXPECT_EQ(c.family, "vases");
  EXPECT_EQ(c.labels.names, family_labels(Family::vases).names);
  ASSERT_EQ(c.shapes.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(c.shapes[i].name, shape_name(Family::vases, i));
    EXPECT_TRUE(
        bitwise_equal(c.shapes[i].mesh, generate_shape(Family::vases, 9, i, 24, c.labels).mesh));
    EXPECT_TRUE(c.shapes[i].source_path.empty());
  }
  EXPECT_EQ(c.find("vases_0004"), 4);
}

TEST(Options, DefaultsValidationAndResolution) {
  SampleOptions o;  // count -1 = the thesis size
  EXPECT_EQ(generate_collection(Family::airplanes, o).shapes.size(), 15u);
  o.count = 0;
  EXPECT_TRUE(generate_collection(Family::chairs, o).shapes.empty());
  o.count = -2;
  EXPECT_THROW(generate_collection(Family::chairs, o), UsageError);
  o.count = 1;
  o.resolution = 5;
  EXPECT_THROW(generate_collection(Family::chairs, o), UsageError);
  const LabelSet labels = family_labels(Family::chairs);
  EXPECT_THROW(generate_shape(Family::chairs, 1, -1, 24, labels), UsageError);
  EXPECT_THROW(design_parameters(Family::chairs, 1, -1), UsageError);
  EXPECT_THROW(generate_shape(Family::chairs, 1, 0, 24, family_labels(Family::vases)), UsageError);
  // Resolution changes the tessellation, not the design.
  for (Family f : all_families()) {
    const LabelSet l = family_labels(f);
    const Shape coarse = generate_shape(f, 1, 2, 8, l), fine = generate_shape(f, 1, 2, 32, l);
    EXPECT_LT(coarse.num_faces(), fine.num_faces()) << family_name(f);
    EXPECT_EQ(coarse.component_names, fine.component_names);
    const Eigen::Vector3d ec =
        coarse.mesh.V.colwise().maxCoeff() - coarse.mesh.V.colwise().minCoeff();
    const Eigen::Vector3d ef = fine.mesh.V.colwise().maxCoeff() - fine.mesh.V.colwise().minCoeff();
    EXPECT_LT((ec - ef).norm(), 0.05 * ef.norm()) << family_name(f);
  }
}

TEST(Options, LabelsFollowTheGivenLabelSet) {
  // A label set in another order (with an extra label) gets the same parts under its own indices.
  LabelSet other;
  for (const char* n : {"extra", "legs", "arm", "seat", "back"}) other.add(n);
  const LabelSet own = family_labels(Family::chairs);
  for (int i = 0; i < 5; ++i) {
    const Shape a = generate_shape(Family::chairs, 3, i, 12, own);
    const Shape b = generate_shape(Family::chairs, 3, i, 12, other);
    ASSERT_EQ(a.num_faces(), b.num_faces());
    for (int f = 0; f < a.num_faces(); ++f)
      ASSERT_EQ(own.names[a.labels[f]], other.names[b.labels[f]]);
  }
}
