#pragma once
/// A part of a mesh as a mesh of its own: the faces of one part (a copied or exchanged part, the
/// faces kept after a deletion) with only the vertices they use.
#include <vector>

#include "partsynth/core/mesh.h"

namespace partsynth {

/// The faces `faces` of `mesh` as a new mesh: its face i is mesh face faces[i], and its vertices
/// are those the faces use, numbered in order of first use (face by face, corner by corner).
/// @throws PreconditionError when a face index is outside [0, #F).
Mesh sub_mesh(const Mesh& mesh, const std::vector<int>& faces);

}  // namespace partsynth
