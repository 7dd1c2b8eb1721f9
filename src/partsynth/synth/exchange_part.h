#pragma once
/// Exchanging a part of the session shape for the same-label part of another shape of the
/// collection (thesis §4.5), with a quality report of every placement.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/session.h"
#include "partsynth/synth/align_contacts.h"

namespace partsynth {

/// How an exchanged part is scaled.
enum class ExchangeScale {
  /// The default: anchor_size. The thesis's contact_diameter (§4.5) scales by how large the two
  /// contacts happen to be, which on real meshes says little about the part's size: on the COSEG
  /// chairs it scaled shape 109's legs 4.8–5.7× onto shape 1 (each leg differently), while the
  /// anchors' ratio keeps the donor's proportions (1.81×). anchor_size also suits a proxy part
  /// (PartOrigin::copy), whose contact is only an OBB estimate (thesis §4.4.2).
  automatic,
  contact_diameter,  ///< thesis §4.5: ratio of the contact diameters of a_pq and a*
  anchor_size,       ///< ratio of the OBB diameters of q and q* (keeps the donor's proportions)
  none,              ///< no scaling
};
/// "auto", "contact", "anchor", "none".
const char* exchange_scale_name(ExchangeScale s);
/// The scale called `name` (one of exchange_scale_name's), or nullopt.
std::optional<ExchangeScale> parse_exchange_scale(const std::string& name);

/// Settings of an exchange.
struct ExchangeOptions {
  ExchangeScale scale = ExchangeScale::automatic;
  /// Donor edge a* (index into the donor shape's graph) to align on; −1: among the donor's edges
  /// between a part with the replaced part's label and a part with the anchor's label, the one
  /// whose parameters are closest to the selected edge's current parameters (eq. 4.10 within M*).
  int donor_edge = -1;
  /// Also replace the parts symmetric to p (thesis §4.5: "to keep symmetry between parts").
  bool replace_symmetric = true;
  /// Radius, in target contact diameters, of the neighbourhood of the contact in which the
  /// surface gap of the quality report is measured.
  double quality_radius = 1.5;
  /// A placed part is reported out of proportion (ExchangeQuality::out_of_proportion, and a
  /// notice) when its size against its anchor's lies outside the collection's range of that
  /// ratio over the relation (from the relation's range of the scale feature s), widened by
  /// proportion_tolerance each way, or differs from the same ratio on the donor by more than a
  /// factor proportion_change (the scaling distorted the donor's proportions: a relation's range
  /// can be wide — one pedestal and four thin legs are both legs–seat — and hide that).
  double proportion_tolerance = 1.25;
  double proportion_change = 2.0;
  /// The largest scale factor an exchange applies (1/max_scale the smallest): a placement that
  /// needs more is refused with a UsageError naming the factor, before anything changes.
  double max_scale = 10.0;
};

/// How well one placed part fits (all lengths relative to the result's bounding-box diagonal).
struct ExchangeQuality {
  int part = -1;    ///< the new part (index in the result)
  int anchor = -1;  ///< the part it was aligned to (index in the result)
  /// |T(c*) − c|: gap between the aligned contact centers (0 up to rounding by construction).
  double center_gap = 0.0;
  /// Angle (rad) between the aligned donor contact normal and the target contact normal.
  double normal_angle = 0.0;
  /// Smallest distance between the placed part's vertices near the contact and the anchor's
  /// faces near it: the gap the eye sees (0 when the surfaces touch or interpenetrate).
  double surface_gap = 0.0;
  /// The placed part lies on the side of the contact plane where the replaced part was.
  bool same_side = true;
  bool mirrored = false;
  double scale = 1.0;
  ExchangeScale scale_mode = ExchangeScale::anchor_size;  ///< the rule that gave `scale`
  /// Proportions, as OBB diameters of a part over its anchor's: the placed part in the result,
  /// the donor part on the donor (what anchor_size keeps) and the replaced part before.
  double size_ratio = 1.0, donor_size_ratio = 1.0, replaced_size_ratio = 1.0;
  /// The collection's range of size_ratio over the new edge's relation (from the relation's
  /// feature range of s, eq. 4.4–4.5, read as part over anchor); NaN when the edge has no relation.
  double size_ratio_min = std::numeric_limits<double>::quiet_NaN();
  double size_ratio_max = std::numeric_limits<double>::quiet_NaN();
  /// The scale feature s of the new edge and the relation's range of s (NaN without a relation).
  double scale_feature = 0.0;
  double scale_feature_min = std::numeric_limits<double>::quiet_NaN();
  double scale_feature_max = std::numeric_limits<double>::quiet_NaN();
  /// size_ratio is outside [size_ratio_min / tol, size_ratio_max · tol], or size_ratio /
  /// donor_size_ratio outside [1/change, change] (ExchangeOptions::proportion_tolerance and
  /// proportion_change).
  bool out_of_proportion = false;
};

/// Result of an exchange: the new session shape and what happened.
struct ExchangeResult {
  SessionShape shape;
  int donor_shape = -1, donor_part = -1, donor_edge = -1;
  std::vector<int> replaced_parts;       ///< indices in the input shape
  std::vector<int> new_parts;            ///< indices in the result, same order
  std::vector<ExchangeQuality> quality;  ///< one per new part
  std::vector<std::string> notices;
  std::optional<EdgeSelection> selection;  ///< the exchanged edge in the result (new part first)
};

/// Replace the first part p of `selection` — and, with replace_symmetric, the parts symmetric to
/// it — by the part p* of collection shape `donor` that has p's label and touches a part with
/// q's label (thesis §4.5). Each replaced part p_i is aligned by align_contacts on its own edge to
/// a part with q's label (q itself for p), using the donor edge a*; a mirrored placement has its
/// faces' winding reversed. The new parts take over the replaced parts' adjacency edges (the
/// aligned edge keeps its contact, which the placed part now meets; other edges keep their old
/// contacts) and symmetry edges; their features and parameters are recomputed from the geometry,
/// other edges keep their (edited) parameters. Every new face records (donor, p*, donor face).
/// The result can be explored and exchanged again. Each placement's proportions are reported
/// (ExchangeQuality), with a notice for a part out of proportion.
/// @throws UsageError for an invalid selection or donor, a donor without a suitable edge, or a
///         placement whose scale factor exceeds options.max_scale (either way).
ExchangeResult exchange_part(const CollectionContext& ctx, const SessionShape& shape,
                             const EdgeSelection& selection, int donor,
                             const ExchangeOptions& options = {});

/// exchange_part on the session's shape and selection, committed to its history.
ExchangeResult exchange_part(Session& session, int donor, const ExchangeOptions& options = {});

}  // namespace partsynth
