#pragma once
/// glTF 2.0 reader (.gltf with embedded or external buffers, and .glb) via tinygltf.
#include <filesystem>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Read a glTF or GLB file (detected by the "glTF" magic, not the extension). Every node with
/// a mesh in the default scene (or in all root nodes when there is no scene) becomes one
/// component named after the node (else its mesh, else "node <i>"), with its world transform
/// (whole parent chain, matrix or TRS) applied; mirroring transforms flip the winding back.
/// Every TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive is read, indexed or not
/// (points and lines are skipped with a warning). Primitives that share a POSITION accessor
/// under the same world transform share vertices. Files written by write_glb (node extras
/// "partsynth_label_index"/"partsynth_label"/"partsynth_component", root extras "partsynth")
/// get their labels, label names, components and face order ("face_order_buffer_view") back.
/// Throws InputError(path, element, problem) for tinygltf errors, unsupported data
/// (non-float positions, sparse accessors, compression extensions), accessor data outside
/// its buffer, indices out of range, non-finite positions, node cycles, a recorded face order
/// that is not a permutation of the faces, or no triangles.
MeshFile read_gltf(const std::filesystem::path& path);

}  // namespace partsynth
