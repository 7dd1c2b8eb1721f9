#pragma once
/// The defects of the messy sample collections (docs/SAMPLE.md "Messy collections"), one
/// function each, one file each (messy_<defect>.cpp). Every function edits a MessyMesh in place,
/// draws only from the given Rng and records what it did in the report. New faces always carry
/// the label of the part they belong to (or are attached to).
#include <map>
#include <string>

#include "partsynth/sample/messy_mesh.h"
#include "partsynth/sample/messy_options.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

/// What make_messy did to one shape: per defect name a count (parts split, faces flipped, …),
/// and the transform drawn.
struct MessyReport {
  std::map<std::string, int> counts;
  double scale = 1;     ///< uniform scale applied ("transform")
  double rotation = 0;  ///< rotation about +y, radians ("transform")
};

/// Every defect step has this signature: edit `m`, draw from `rng`, record in `r`.
using DefectStep = void(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r);

/// "missing-parts": with missing_part_probability, remove one
/// component of a label that has several (the label keeps at least one part).
DefectStep remove_missing_part;
/// "extra-parts": with extra_part_probability, copy a component of a label that has several and
/// place the copy halfway to the nearest other component of that label (a middle leg, a third
/// handle), as a new component with the same label.
DefectStep add_extra_part;
/// "split": each part with at least 24 faces is, with split_probability, cut into 2..
/// split_pieces_max separate components by bands of face centroids along its longest
/// bounding-box axis (slats of a seat, a leg as stacked tubes); the pieces get their own copies
/// of the vertices on the cuts.
DefectStep split_parts;
/// "small-parts": small_parts_min..max bolts/caps (closed 8-sided frusta, 0.6–1.5% of the
/// diagonal) sunk 40% into a face picked by area, labelled as that face's part; and with
/// glide_probability a glide (flat frustum) under every part that rests on the ground.
DefectStep add_small_parts;
/// "internal": with internal_probability per component (>= 12 faces), a patch of up to a quarter
/// of its faces copied, shrunk to 80% about the component's centre, reversed: hidden inner faces.
DefectStep add_internal_faces;
/// "slivers": a sliver_edge_share of the faces have their longest edge split by 4..8 points; the
/// faces on that edge become fans of long thin triangles (the mesh stays connected).
DefectStep split_sliver_edges;
/// "dense": dense_patches patches (up to 2% of the faces, within one component) subdivided 1→4
/// twice; their border is left with T-junctions, as in real models.
DefectStep subdivide_dense_patches;
/// "non-manifold": `fins` triangles, each on an existing edge of a random face and a point
/// below it, so that the edge has three faces.
DefectStep add_fins;
/// "double-sided": a double_sided_share of the faces repeated with the opposite winding on the
/// same vertices.
DefectStep add_double_sided_faces;
/// "seams": with seam_probability per component, the faces on one side of a random plane through
/// its centre get their own copies of the vertices they share with the other side (an unwelded
/// seam); with soup_probability, every face of the component gets its own three vertices.
DefectStep unweld_seams;
/// "flip": each face reversed with flip_face_share, each component with
/// flip_component_probability.
DefectStep flip_windings;
/// "transform": scale by a factor log-uniform in [1/scale_max, scale_max] about the origin and
/// rotate by U(−rotation_max, rotation_max) about the up axis (+y); the lowest point stays at
/// the same height.
DefectStep transform_shape;

}  // namespace partsynth::sample
