#pragma once
/// What the preparation of one shape did (prepare_shape.h): the figures `features` and
/// `coanalyze` print per shape and return in their JSON output.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace partsynth {

/// Per-shape summary of the preparation steps. Counts refer to the stored (imported) mesh unless
/// said otherwise; the stored mesh itself is never changed.
struct PreparationReport {
  int faces = 0;              ///< faces of the stored mesh
  int vertices = 0;           ///< vertices of the stored mesh used by some face
  double weld_tolerance = 0;  ///< absolute welding distance (model units)
  int vertices_welded = 0;  ///< used vertices merged into another one (vertices − working vertices)
  int degenerate_faces = 0;   ///< set aside: repeated vertex after welding, or zero area
  int duplicate_faces = 0;    ///< set aside: same three (welded) vertices as an earlier face
  int components_before = 0;  ///< connected components (shared vertices) of the stored mesh
  int components_welded = 0;  ///< … of the working copy after welding and setting faces aside
  int components_after = 0;   ///< … after small components were absorbed into their host
  int small_components_absorbed = 0;  ///< components attached to their nearest larger part
  int gaps_bridged = 0;           ///< proximity edges joining separate components (geodesic graph)
  double largest_gap = 0;         ///< longest such edge divided by the bounding-box diagonal
  int faces_reoriented = 0;       ///< working faces whose winding was reversed
  int orientation_conflicts = 0;  ///< patches that cannot be oriented consistently (Möbius-like)

  /// True when the working copy has the stored mesh's faces, vertices and windings unchanged.
  bool unchanged() const {
    return vertices_welded == 0 && degenerate_faces == 0 && duplicate_faces == 0 &&
           faces_reoriented == 0;
  }
  bool operator==(const PreparationReport& o) const;
};

/// The report's fields by name, in a fixed order (the cache encoding, JSON and sums use it).
struct PreparationCount {
  const char* name;
  int PreparationReport::*field;
};
struct PreparationMeasure {
  const char* name;
  double PreparationReport::*field;
};
const std::vector<PreparationCount>& preparation_counts();
const std::vector<PreparationMeasure>& preparation_measures();  ///< weld_tolerance, largest_gap

/// One line, e.g. "12 welded, 3 degenerate + 0 duplicate faces set aside, components 40 -> 31
/// (+5 absorbed -> 26), 25 gaps bridged (largest 0.8% of the diagonal), 17 faces re-oriented".
std::string describe(const PreparationReport& r);

/// Compact text encoding for the result cache ("key=value;" pairs) and its inverse (nullopt for
/// anything malformed or from another version).
std::string encode_preparation_report(const PreparationReport& r);
std::optional<PreparationReport> decode_preparation_report(std::string_view text);

}  // namespace partsynth
