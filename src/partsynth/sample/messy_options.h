#pragma once
/// Options of the "messy" sample collections (`partsynth sample --messy`): which repository-model
/// defects are applied to the built-in shapes and how strongly. docs/SAMPLE.md "Messy
/// collections" lists every defect and level.
#include <string>
#include <string_view>
#include <vector>

namespace partsynth::sample {

/// One kind of defect; each has a name accepted by parse_defects.
enum class Defect {
  split,          ///< "split": parts cut into several separate components (slats, stacked tubes)
  small_parts,    ///< "small-parts": bolts, caps and glides added as small closed components
  seams,          ///< "seams": unwelded seams and duplicated vertices (soup pieces)
  flip,           ///< "flip": faces and whole components with reversed winding
  internal,       ///< "internal": hidden inner copies of face patches inside parts
  double_sided,   ///< "double-sided": faces repeated with the opposite winding
  non_manifold,   ///< "non-manifold": fins — a third face on existing edges
  slivers,        ///< "slivers": edges split into long thin triangle fans
  dense,          ///< "dense": patches subdivided twice (T-junctions at their border)
  transform,      ///< "transform": random uniform scale and a small rotation about the up axis
  extra_parts,    ///< "extra-parts": a copy of a repeated part placed between two of them
  missing_parts,  ///< "missing-parts": one part of a repeated label removed
};

/// Every defect in the order make_messy applies them.
const std::vector<Defect>& all_defects();
/// Its name ("small-parts", …) and a one-line description.
std::string defect_name(Defect d);
std::string defect_description(Defect d);
/// Comma-separated defect names, or "all"; UsageError naming the unknown name otherwise.
std::vector<Defect> parse_defects(std::string_view list);

/// How strongly the defects act; filled from a level by messy_intensity.
struct MessyIntensity {
  double split_probability = 0;                  ///< per part (with >= 24 faces)
  int split_pieces_max = 1;                      ///< pieces 2..max
  int small_parts_min = 0, small_parts_max = 0;  ///< bolts/caps on part surfaces
  double glide_probability = 0;                  ///< per part resting on the ground
  double seam_probability = 0;                   ///< per component: a planar unwelded seam
  double soup_probability = 0;            ///< per component: every face its own three vertices
  double flip_face_share = 0;             ///< share of faces reversed one by one
  double flip_component_probability = 0;  ///< per component: reversed as a whole
  double internal_probability = 0;        ///< per component: an inner copy of a face patch
  double double_sided_share = 0;          ///< share of faces repeated reversed
  int fins = 0;                           ///< non-manifold fins per shape
  double sliver_edge_share = 0;           ///< share of faces whose longest edge is split
  int dense_patches = 0;                  ///< subdivided patches per shape
  double scale_max = 1;                   ///< scale factor log-uniform in [1/scale_max, scale_max]
  double rotation_max = 0;                ///< rotation about the up axis in [-max, max] radians
  double extra_part_probability = 0;      ///< per shape
  double missing_part_probability = 0;    ///< per shape
};

/// Level 0 = clean (nothing), 1 = light, 2 = typical repository model (the default of
/// `--messy`), 3 = heavy. UsageError outside 0..3.
MessyIntensity messy_intensity(int level);

/// What `--messy` asks for: the defects applied (all by default) at the level's intensity.
struct MessyOptions {
  int level = 0;                ///< 0 = clean collection
  std::vector<Defect> defects;  ///< empty = all_defects()
  bool active() const { return level > 0; }
  /// True when `d` is applied.
  bool has(Defect d) const;
};

}  // namespace partsynth::sample
