#include "partsynth/io/write_mesh_file.h"

#include "partsynth/core/error.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/io/write_glb.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/io/write_ply.h"

namespace partsynth {

void write_mesh_file(const std::filesystem::path& path, const Shape& shape,
                     const LabelSet& labels) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return write_obj(path, shape, labels);
  if (ext == ".ply") return write_ply(path, shape, labels);
  if (ext == ".glb") return write_glb(path, shape, labels);
  throw UsageError("cannot write '" + path.string() + "': unsupported output format '" +
                   path.extension().string() + "' (expected .obj, .ply, .glb)");
}

}  // namespace partsynth
