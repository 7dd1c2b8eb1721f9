#pragma once
/// glTF 2.0 reader (.gltf with embedded data: buffers, and .glb) via tinygltf.
#include <cstddef>
#include <filesystem>
#include <string_view>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Budget of a glTF file's expanded node hierarchy: instanced vertices + indices + primitives +
/// node visits may total k_gltf_instanced_elements_per_byte per byte of the file, at least
/// k_gltf_min_instanced_elements and never more than k_gltf_max_instanced_elements (about
/// 13 million triangles, under 1 GB while reading), so a small file that instances a node DAG
/// 10^8 times is refused in milliseconds instead of spinning and growing to gigabytes.
inline constexpr size_t k_gltf_instanced_elements_per_byte = 16;
inline constexpr size_t k_gltf_min_instanced_elements = 1'000'000;
inline constexpr size_t k_gltf_max_instanced_elements = 40'000'000;

/// Read a glTF or GLB file (detected by the "glTF" magic, not the extension). Every node with
/// a mesh in the default scene (or in all root nodes when there is no scene) becomes one
/// component named after the node (else its mesh, else "node <i>"), with its world transform
/// (whole parent chain, matrix or TRS) applied; mirroring transforms flip the winding back.
/// Every TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive is read, indexed or not
/// (points and lines are skipped with a warning). Primitives that share a POSITION accessor
/// under the same world transform share vertices. Files written by write_glb (node extras
/// "partsynth_label_index"/"partsynth_label"/"partsynth_component", root extras "partsynth")
/// get their labels, label names, components and face order ("face_order_buffer_view") back.
/// Nothing but the named file is read: a buffer or image whose "uri" is not a data: URI is refused
/// ("buffer K: external URI refused"; tinygltf's file callbacks refuse too), and messages never
/// name another path or file size. The JSON may nest at most k_max_json_depth levels.
/// Throws InputError(path, element, problem) for tinygltf errors, external URIs, JSON nested too
/// deeply, unsupported data (non-float positions, sparse accessors, compression extensions),
/// accessor data outside its buffer, indices out of range, non-finite positions, node cycles, an
/// expansion over the instancing budget, a recorded face order that is not a permutation of the
/// faces, no triangles, and everything finish_mesh_file checks.
MeshFile read_gltf(const std::filesystem::path& path);

/// read_gltf on bytes already in memory; `path` names them in messages and gives shape.name.
MeshFile parse_gltf(std::string_view data, const std::filesystem::path& path);

}  // namespace partsynth
