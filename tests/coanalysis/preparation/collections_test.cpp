// Preparation over whole collections: nothing changes on the clean COSEG chairs and the clean
// built-in families; messy sample chairs lose most of their extra components.
#include <gtest/gtest.h>

#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/sample/generate.h"
#include "real_data.h"

namespace partsynth {
namespace {

TEST(PreparationInvariant, CosegChairsAreLeftAsTheyAre) {
  PARTSYNTH_REQUIRE_DATASET(testing::coseg_chairs_dir());
  const Collection c = testing::coseg_chairs();
  ASSERT_EQ(c.shapes.size(), 23u);
  for (const Shape& s : c.shapes) {
    const PreparedShape p = prepare_shape(s.mesh);
    EXPECT_EQ(p.report.vertices_welded, 0) << s.name;
    EXPECT_EQ(p.report.faces_reoriented, 0) << s.name;
    EXPECT_EQ(p.report.orientation_conflicts, 0) << s.name;
    EXPECT_EQ(p.report.components_welded, p.report.components_before) << s.name;
    EXPECT_EQ(p.mesh.num_faces() + p.report.degenerate_faces + p.report.duplicate_faces,
              s.num_faces())
        << s.name;
  }
}

TEST(PreparationInvariant, CleanSampleShapesAreUnchanged) {
  for (sample::Family fam : sample::all_families()) {
    sample::SampleOptions o;
    o.count = 6;
    const Collection c = sample::generate_collection(fam, o);
    for (const Shape& s : c.shapes) {
      const PreparedShape p = prepare_shape(s.mesh);
      EXPECT_TRUE(p.report.unchanged()) << s.name << ": " << describe(p.report);
      EXPECT_EQ(p.mesh.F, s.mesh.F) << s.name;
      // One shell per part, except the candelabra base (stand, arm tubes and cups: one part).
      if (fam == sample::Family::candelabra)
        EXPECT_GE(p.report.components_before, s.num_components()) << s.name;
      else
        EXPECT_EQ(p.report.components_before, s.num_components()) << s.name;
      EXPECT_EQ(p.report.components_welded, p.report.components_before) << s.name;
      EXPECT_EQ(p.report.small_components_absorbed, 0) << s.name;
    }
  }
}

TEST(PreparationOnMessyShapes, WeldsFlipsSetsAsideAndAbsorbs) {
  sample::SampleOptions o;
  o.count = 12;
  o.messy.level = 2;
  const Collection messy = sample::generate_collection(sample::Family::chairs, o);
  o.messy.level = 0;
  const Collection clean = sample::generate_collection(sample::Family::chairs, o);
  long before = 0, after = 0, parts = 0, welded = 0, reoriented = 0, aside = 0, absorbed = 0;
  for (size_t i = 0; i < messy.shapes.size(); ++i) {
    const PreparedShape p = prepare_shape(messy.shapes[i].mesh);
    before += p.report.components_before;
    after += p.report.components_after;
    parts += clean.shapes[i].num_components();
    welded += p.report.vertices_welded;
    reoriented += p.report.faces_reoriented;
    aside += p.report.duplicate_faces + p.report.degenerate_faces;
    absorbed += p.report.small_components_absorbed;
    EXPECT_LE(p.report.components_after, p.report.components_welded);
    EXPECT_LE(p.report.components_welded, p.report.components_before);
    // Every stored face maps to a working face.
    ASSERT_EQ(p.working_face.size(), messy.shapes[i].num_faces());
    EXPECT_GE(p.working_face.minCoeff(), 0);
    EXPECT_LT(p.working_face.maxCoeff(), p.mesh.num_faces());
  }
  EXPECT_GT(welded, 0);
  EXPECT_GT(reoriented, 0);
  EXPECT_GT(aside, 0);
  EXPECT_GT(absorbed, 0);
  // Soup pieces, seams and bolts are gone: at most half the components are left, and not many
  // more than the clean shapes' parts (split pieces stay separate).
  EXPECT_LT(2 * after, before) << before << " -> " << after << " (clean parts " << parts << ")";
  EXPECT_LT(after, 3 * parts);
}

}  // namespace
}  // namespace partsynth
