// Tested by tests/server/preview_mesh_test.cpp (decodes the PSM1 meshes the server sends).
#include "server/mesh_binary.h"

#include <cstdint>

#include "partsynth/core/byte_order.h"

namespace partsynth::server {

std::string encode_psm1(const Mesh& mesh, const Eigen::VectorXi& labels,
                        const Eigen::VectorXi& parts) {
  const auto nv = static_cast<uint32_t>(mesh.num_vertices());
  const auto nf = static_cast<uint32_t>(mesh.num_faces());
  std::string out;
  out.reserve(12 + 12 * size_t{nv} + 20 * size_t{nf});
  out.append("PSM1", 4);
  put_le(out, nv);
  put_le(out, nf);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) put_le(out, static_cast<float>(mesh.V(v, c)));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) put_le(out, static_cast<uint32_t>(mesh.F(f, c)));
  for (const Eigen::VectorXi* per_face : {&labels, &parts}) {
    const bool given = per_face->size() == mesh.F.rows();
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      put_le(out, static_cast<int32_t>(given ? (*per_face)[f] : -1));
  }
  return out;
}

}  // namespace partsynth::server
