// How an exchanged part is scaled (thesis §4.5) and how its proportions are reported: the default
// keeps the donor part's size relative to the part it sits on; contact diameters can blow a part
// up, which the report now shows and a bound refuses. The before/after shapes are written as GLB
// into build/test-artifacts/exchange-scale/ to look at.
#include <filesystem>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "partsynth/explore/session.h"
#include "partsynth/param/analyze_collection.h"
#include "partsynth/synth/exchange_part.h"
#include "partsynth/synth/export_session_shape.h"
#include "real_data.h"
#include "test_meshes.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using testing::append_part;
using testing::box_mesh;

fs::path artifacts() {
  const fs::path p = fs::path(PARTSYNTH_BINARY_DIR) / "test-artifacts" / "exchange-scale";
  fs::create_directories(p);
  return p;
}

/// A chair: a seat (label 1) on four legs (label 0) `leg` half-thick, 0.4 high. With `pin`, each
/// leg stops 0.02 below the seat and reaches into it through a pin 0.008 half-thick (one part
/// with the leg: they intersect), so its contact with the seat is the pin's small cross-section.
Shape chair(const std::string& name, double leg, bool pin, double seat_half = 0.5) {
  Shape s;
  s.name = name;
  for (int k = 0; k < 4; ++k) {
    const double x = (k & 1) ? 0.38 : -0.38, z = (k & 2) ? 0.38 : -0.38;
    if (pin) {
      append_part(s, box_mesh({x, 0.19, z}, {leg, 0.19, leg}), 0);
      append_part(s, box_mesh({x, 0.395, z}, {0.008, 0.03, 0.008}), 0);
    } else {
      append_part(s, box_mesh({x, 0.2, z}, {leg, 0.2, leg}), 0);
    }
  }
  append_part(s, box_mesh({0, 0.44, 0}, {seat_half, 0.05, seat_half}), 1);
  return s;
}

std::shared_ptr<const CollectionContext> pin_chairs() {
  Collection c;
  c.family = "chairs";
  c.labels.add("legs");
  c.labels.add("seat");
  c.shapes = {chair("plain", 0.04, false), chair("pinned", 0.04, true),
              chair("plain-thin", 0.035, false, 0.48), chair("plain-wide", 0.045, false, 0.52)};
  CollectionAnalysis a = analyze_collection(c);
  return std::make_shared<const CollectionContext>(
      make_collection_context(std::move(c), std::move(a)));
}

TEST(ExchangeScale, DefaultKeepsTheDonorsProportionsWhereContactsWouldBlowItUp) {
  const auto ctx = pin_chairs();
  Session s(ctx);
  s.select_shape("plain");
  s.select_edge("legs", "seat");
  ASSERT_EQ(s.shape().graph.symmetric_group(resolve_parts(s.shape(), *ctx, "legs")[0]).size(), 4u);
  export_session_shape(artifacts() / "before.glb", s.shape(), *ctx);
  const int donor = ctx->shape_index("pinned");

  // Default ("auto" = anchor): the seats are equal, so the legs keep their size.
  const ExchangeResult r = exchange_part(s, donor);
  export_session_shape(artifacts() / "after-default.glb", s.shape(), *ctx);
  ASSERT_EQ(r.quality.size(), 4u);
  for (const ExchangeQuality& q : r.quality) {
    EXPECT_EQ(q.scale_mode, ExchangeScale::anchor_size);
    EXPECT_NEAR(q.scale, 1.0, 1e-9);
    EXPECT_NEAR(q.size_ratio, q.donor_size_ratio, 1e-9);  // the donor's proportions, kept
    EXPECT_FALSE(q.out_of_proportion);
    ASSERT_TRUE(std::isfinite(q.size_ratio_min));
    EXPECT_GE(q.size_ratio * 1.0001, q.size_ratio_min);
    EXPECT_LE(q.size_ratio, q.size_ratio_max * 1.0001);
    EXPECT_GE(q.scale_feature, q.scale_feature_min - 1e-9);
    EXPECT_LE(q.scale_feature, q.scale_feature_max + 1e-9);
  }
  EXPECT_TRUE(r.notices.empty());

  // The thesis's contact diameters: the pin's small contact scales the legs 0.04/0.008 = 5×.
  s.undo();
  ExchangeOptions contact;
  contact.scale = ExchangeScale::contact_diameter;
  const ExchangeResult big = exchange_part(s, donor, contact);
  export_session_shape(artifacts() / "after-contact.glb", s.shape(), *ctx);
  ASSERT_EQ(big.quality.size(), 4u);
  for (const ExchangeQuality& q : big.quality) {
    EXPECT_GT(q.scale, 4.0);
    EXPECT_GT(q.size_ratio, 4.0 * q.replaced_size_ratio);
    EXPECT_TRUE(q.out_of_proportion);
    EXPECT_GT(q.size_ratio, q.size_ratio_max * 1.25);
  }
  ASSERT_FALSE(big.notices.empty());
  EXPECT_NE(big.notices[0].find("out of proportion"), std::string::npos) << big.notices[0];

  // A bound on the scale factor refuses the placement and changes nothing.
  s.undo();
  const int history = s.history_size();
  contact.max_scale = 3.0;
  try {
    exchange_part(s, donor, contact);
    ADD_FAILURE() << "a 5× scale passed a 3× bound";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("would be scaled"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.history_size(), history);
}

// The case: shape 109's legs onto COSEG chair 1 (contact diameters scaled them 4.8–5.7×).
TEST(ExchangeScale, CosegLegsOf109OntoChair1KeepTheirProportions) {
  PARTSYNTH_REQUIRE_DATASET(testing::coseg_chairs_dir());
  Collection c = testing::coseg_chairs();
  CollectionAnalysis a = analyze_collection(c);
  const auto ctx = std::make_shared<const CollectionContext>(
      make_collection_context(std::move(c), std::move(a)));
  Session s(ctx);
  s.select_shape("1");
  s.select_edge("legs", "seat");
  export_session_shape(artifacts() / "coseg-1-before.glb", s.shape(), *ctx);
  const ExchangeResult r = exchange_part(s, ctx->shape_index("109"));
  export_session_shape(artifacts() / "coseg-1-legs-of-109.glb", s.shape(), *ctx);
  ASSERT_EQ(r.quality.size(), 4u);
  for (const ExchangeQuality& q : r.quality) {
    EXPECT_NEAR(q.scale, r.quality[0].scale, 1e-9);  // one scale for the four legs
    EXPECT_GT(q.scale, 1.5);
    EXPECT_LT(q.scale, 2.2);
    EXPECT_NEAR(q.size_ratio, q.donor_size_ratio, 0.02 * q.donor_size_ratio);
    EXPECT_FALSE(q.out_of_proportion)
        << q.size_ratio << " in [" << q.size_ratio_min << ", " << q.size_ratio_max << "]";
  }
  s.undo();
  ExchangeOptions contact;
  contact.scale = ExchangeScale::contact_diameter;
  const ExchangeResult big = exchange_part(s, ctx->shape_index("109"), contact);
  export_session_shape(artifacts() / "coseg-1-legs-of-109-contact.glb", s.shape(), *ctx);
  double kmax = 0;
  int flagged = 0;
  for (const ExchangeQuality& q : big.quality)
    kmax = std::max(kmax, q.scale), flagged += q.out_of_proportion;
  EXPECT_GT(kmax, 4.0);
  EXPECT_GT(flagged, 0);
}

}  // namespace
}  // namespace partsynth
