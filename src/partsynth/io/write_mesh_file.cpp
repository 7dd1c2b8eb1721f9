#include "partsynth/io/write_mesh_file.h"

#include "partsynth/core/error.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/write_glb.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/io/write_off.h"
#include "partsynth/io/write_ply.h"

namespace partsynth {

void write_mesh_file(const std::filesystem::path& path, const Shape& shape,
                     const LabelSet& labels) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return write_obj(path, shape, labels);
  if (ext == ".ply") return write_ply(path, shape, labels);
  if (ext == ".glb") return write_glb(path, shape, labels);
  if (ext == ".off") {
    // OFF has no labels: they go to a .seg file beside it (written first).
    std::filesystem::path seg = path;
    seg.replace_extension(".seg");
    check_writable(shape, labels);
    write_seg(
        seg, shape.labels.size() ? shape.labels : Eigen::VectorXi::Constant(shape.num_faces(), -1));
    return write_off(path, shape, labels);
  }
  throw UsageError("cannot write '" + path.string() + "': unsupported output format '" +
                   path.extension().string() + "' (expected .obj, .ply, .glb, .off)");
}

}  // namespace partsynth
