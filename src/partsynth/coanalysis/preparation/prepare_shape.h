#pragma once
/// Preparation of a stored mesh for the co-analysis features (docs/PREPARATION.md): welding,
/// degenerate and duplicate faces set aside, consistent winding, components and small-component
/// absorption, and the proximity edges that connect components for geodesic features. The
/// stored mesh is never changed: the result is a working copy with maps back to the stored
/// faces, so that every value computed on it lands on a stored face.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/preparation/preparation_report.h"
#include "partsynth/core/mesh.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

/// Settings of prepare_shape. Every value that changes the working copy is part of key().
struct PreparationOptions {
  /// Off: the working copy is the stored mesh (no weld, nothing set aside, no re-orientation);
  /// components and bridges are still computed.
  bool enabled = true;
  /// Welding distance relative to the bounding-box diagonal of the used vertices.
  double weld_relative = 1e-5;
  /// Faces with area <= this × the squared diagonal are degenerate.
  double degenerate_relative_area = 1e-14;
  /// Components with less than this share of the total area are absorbed into their nearest part.
  double small_component_share = 0.005;
  /// Make windings consistent (orient_faces).
  bool orient = true;

  /// Canonical text of the algorithm version and every setting (feature cache keys include it).
  std::string key() const;
  /// Throws PreconditionError naming the setting when a value is out of range.
  void validate() const;
};

/// The working copy of one stored mesh and how it maps back.
struct PreparedShape {
  Mesh mesh;                      ///< working copy: welded, kept faces, consistent winding
  Eigen::VectorXi original_face;  ///< per working face: the stored face it is
  Eigen::VectorXi working_face;   ///< per stored face: the working face whose values it takes
                                  ///< (itself; the face it duplicates; a neighbour of a
                                  ///< degenerate face, else the nearest face)
  Eigen::VectorXi vertex_map;     ///< per stored vertex: its working vertex, −1 when unused
  Eigen::VectorXi component;      ///< per working face: connected component (shared vertices)
  Eigen::VectorXi part;           ///< per working face: component after small ones were absorbed
  int num_components = 0, num_parts = 0;
  std::vector<GraphEdge> bridges;  ///< proximity edges joining the working copy's components
  PreparationReport report;
};

/// Prepare `stored` (any valid mesh: indices in range, finite coordinates): weld vertices within
/// weld_relative × diagonal, set aside degenerate and duplicate faces, orient windings, find the
/// components, absorb small components and compute the bridge edges (see the files of this
/// folder for each step). Deterministic. When every face would be set aside the working copy
/// keeps all stored faces unwelded. O(F log F); about 0.1 s for 100k faces.
/// @throws PreconditionError for invalid options.
PreparedShape prepare_shape(const Mesh& stored, const PreparationOptions& options = {});

/// Rows of `working_rows` (one per working face) spread onto the stored faces: row f of the
/// result is row working_face[f].
template <typename Matrix>
Matrix to_stored_faces(const PreparedShape& p, const Matrix& working_rows) {
  Matrix out(p.working_face.size(), working_rows.cols());
  for (Eigen::Index f = 0; f < p.working_face.size(); ++f)
    out.row(f) = working_rows.row(p.working_face[f]);
  return out;
}

}  // namespace partsynth
