#pragma once
/// Exchanging a part of the session shape for the same-label part of another shape of the
/// collection (thesis §4.5), with a quality report of every placement.
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/session.h"
#include "partsynth/synth/align_contacts.h"

namespace partsynth {

/// How an exchanged part is scaled.
enum class ExchangeScale {
  /// contact_diameter, except for a replaced part that is a copy (a proxy, PartOrigin::copy):
  /// its contact was only approximated from OBB crossings (thesis §4.4.2), so its diameter says
  /// little about the size the swapped-in part should have; anchor_size is used instead.
  automatic,
  contact_diameter,  ///< thesis §4.5: ratio of the contact diameters of a_pq and a*
  anchor_size,       ///< ratio of the OBB diameters of q and q* (keeps the donor's proportions)
  none,              ///< no scaling
};
/// "auto", "contact", "anchor", "none".
const char* exchange_scale_name(ExchangeScale s);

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
  ExchangeScale scale_mode = ExchangeScale::contact_diameter;  ///< the rule that gave `scale`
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
/// The result can be explored and exchanged again.
/// @throws UsageError for an invalid selection or donor, or a donor without a suitable edge.
ExchangeResult exchange_part(const CollectionContext& ctx, const SessionShape& shape,
                             const EdgeSelection& selection, int donor,
                             const ExchangeOptions& options = {});

/// exchange_part on the session's shape and selection, committed to its history.
ExchangeResult exchange_part(Session& session, int donor, const ExchangeOptions& options = {});

}  // namespace partsynth
