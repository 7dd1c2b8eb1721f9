// Tested by tests/server/collection_api_test.cpp (GET /api/shapes/N/mesh decoded and compared).
#include "server/shape_mesh.h"

#include "server/http_json.h"
#include "server/mesh_binary.h"

namespace partsynth::server {
namespace {

/// Part per face of `shape` from the analysis, when `ctx` analyzed this very shape; else empty.
Eigen::VectorXi analyzed_parts(const CollectionContext* ctx, const Shape& shape) {
  if (!ctx) return {};
  for (size_t i = 0; i < ctx->shapes.size(); ++i)
    if (ctx->shapes[i].name == shape.name && ctx->part_of_face[i].size() == shape.num_faces() &&
        ctx->shapes[i].mesh.V.rows() == shape.mesh.V.rows())
      return ctx->part_of_face[i];
  return {};
}

}  // namespace

std::string collection_shape_psm1(const ServerState& state, int index, std::string* name) {
  const long generation = state.collection.generation();
  const auto names = state.collection.shape_names();
  if (index < 0 || index >= static_cast<int>(names->size()))
    throw HttpError(404, "no shape " + std::to_string(index) + " (the collection has " +
                             std::to_string(names->size()) + ")");
  const EncodedMeshCache::Entry e = state.meshes.get(generation, index, [&] {
    const Shape shape = state.collection.open().load_shape((*names)[static_cast<size_t>(index)]);
    const auto ctx = state.collection.context();
    return EncodedMeshCache::Entry{
        shape.name, std::make_shared<const std::string>(
                        encode_psm1(shape.mesh, shape.labels, analyzed_parts(ctx.get(), shape)))};
  });
  if (name) *name = e.name;
  return *e.psm1;
}

}  // namespace partsynth::server
