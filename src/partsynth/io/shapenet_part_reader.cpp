// Tested by tests/datasets/shapenet_import_test.cpp (ShapeNet-Part layouts built from the samples).
#include "partsynth/io/shapenet_part_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "partsynth/core/error.h"
#include "partsynth/core/mesh_check.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/io/point_label_transfer.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/shapenet_reader.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// One model's point file (and label file, for the .pts layout).
struct PointSource {
  std::string synset, model;
  fs::path points, labels;  ///< labels empty for the text layout
};

/// Parse `columns` numbers per non-blank line; the first three are a point, column `label_col`
/// (when >= 0) its label.
LabeledPoints parse_point_lines(std::string_view data, const std::string& file, int columns,
                                int label_col) {
  std::vector<double> xyz;
  std::vector<int> labels;
  xyz.reserve(std::min<size_t>(data.size() / 2, 3'000'000));
  text::LineReader lines(data);
  std::string_view line, tok;
  while (lines.next(line)) {
    if (text::trim(line).empty()) continue;
    const auto fail = [&](const std::string& problem) {
      throw InputError(file, "line " + std::to_string(lines.line_no()), problem);
    };
    text::Tokens t(line);
    int n = 0;
    while (t.next(tok)) {
      if (n == label_col) {
        int l;
        if (!text::parse_int(tok, l) || l < -1)
          fail("label " + text::quoted(tok) + " is not an integer >= -1");
        labels.push_back(l);
      } else if (n < 3) {
        double x;
        if (!text::parse_double(tok, x))
          fail("coordinate " + text::quoted(tok) + " is not a number");
        if (!std::isfinite(x) || std::fabs(x) > k_max_abs_coordinate)
          fail("coordinate " + text::quoted(tok) + " is not finite or outside [-1e12, 1e12]");
        xyz.push_back(x);
      }
      ++n;
    }
    if (n != columns) {
      if (label_col >= 0 && n < columns)
        fail("expected " + std::to_string(columns) + " columns x y z nx ny nz label, got " +
             std::to_string(n) + " (a point file without labels?)");
      fail("expected " + std::to_string(columns) + " numbers, got " + std::to_string(n));
    }
  }
  LabeledPoints out;
  const auto np = static_cast<Eigen::Index>(xyz.size() / 3);
  if (np == 0) throw InputError(file, "", "no points");
  out.points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      xyz.data(), np, 3);
  if (label_col >= 0) out.labels = Eigen::Map<const Eigen::VectorXi>(labels.data(), np);
  return out;
}

bool is_point_synset(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir / "points", ec)) return true;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec))
    if (lower_extension(it->path()) == ".txt" && it->is_regular_file(ec)) return true;
  return false;
}

std::vector<PointSource> list_points(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "",
                     "cannot open folder: " + (ec ? ec.message() : std::string("not a folder")));
  std::vector<fs::path> synsets;
  if (fs::is_directory(dir / "points", ec)) {
    synsets.push_back(dir);
  } else {
    fs::directory_iterator it(dir, ec), end;
    if (ec) throw InputError(dir.string(), "", "cannot open folder: " + ec.message());
    for (; it != end; it.increment(ec)) {
      if (ec) throw InputError(dir.string(), "", "cannot list folder: " + ec.message());
      if (it->path().filename().string().front() == '.') continue;
      std::error_code ec2;
      if (it->is_directory(ec2) && is_point_synset(it->path())) synsets.push_back(it->path());
    }
  }
  std::vector<PointSource> out;
  for (const fs::path& s : synsets) {
    const std::string synset = (s.filename().empty() ? s.parent_path() : s).filename().string();
    const bool pts_layout = fs::is_directory(s / "points", ec);
    const fs::path folder = pts_layout ? s / "points" : s;
    fs::directory_iterator it(folder, ec), end;
    if (ec) throw InputError(folder.string(), "", "cannot open folder: " + ec.message());
    for (; it != end; it.increment(ec)) {
      if (ec) throw InputError(folder.string(), "", "cannot list folder: " + ec.message());
      const fs::path p = it->path();
      const std::string ext = lower_extension(p);
      if (p.filename().string().front() == '.' || ext != (pts_layout ? ".pts" : ".txt")) continue;
      PointSource src;
      src.synset = synset;
      src.model = p.stem().string();
      check_name(src.model, p.string(), "", "model id (the file name)");
      src.points = p;
      if (pts_layout) {
        src.labels = s / "points_label" / (src.model + ".seg");
        if (!fs::is_regular_file(src.labels, ec))
          throw InputError(
              p.string(), "",
              "a point file without labels: points_label/" + src.model + ".seg is missing");
      }
      out.push_back(std::move(src));
    }
  }
  if (out.empty())
    throw InputError(dir.string(), "",
                     "no ShapeNet-Part point files found (expected <synset>/points/<model>.pts "
                     "with <synset>/points_label/<model>.seg, or <synset>/<model>.txt)");
  std::sort(out.begin(), out.end(), [](const PointSource& a, const PointSource& b) {
    return a.synset != b.synset ? a.synset < b.synset : a.model < b.model;
  });
  return out;
}

/// Category names from synsetoffset2category.txt ("Chair\t03001627" per line), if present.
std::map<std::string, std::string> category_names(const fs::path& dir) {
  std::map<std::string, std::string> out;
  const fs::path file = dir / "synsetoffset2category.txt";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return out;
  const std::string data = read_file_bytes(file);
  text::LineReader lines(data);
  std::string_view line, name, id;
  while (lines.next(line)) {
    text::Tokens t(line);
    if (t.next(name) && t.next(id) && name_problem(name).empty()) out[std::string(id)] = name;
  }
  return out;
}

}  // namespace

LabeledPoints read_pts_seg(const fs::path& pts, const fs::path& seg) {
  LabeledPoints out = parse_point_lines(FileView(pts).bytes(), pts.string(), 3, -1);
  out.labels = read_seg(seg, -1);
  if (out.labels.size() != out.points.rows())
    throw InputError(seg.string(), "",
                     "has " + std::to_string(out.labels.size()) + " labels but " + pts.string() +
                         " has " + std::to_string(out.points.rows()) + " points");
  return out;
}

LabeledPoints read_point_text(const fs::path& txt) {
  return parse_point_lines(FileView(txt).bytes(), txt.string(), 7, 6);
}

int count_shapenet_part(const fs::path& dir) { return static_cast<int>(list_points(dir).size()); }

DatasetCollection read_shapenet_part(const fs::path& dir, const ShapeNetPartOptions& options,
                                     Progress* progress) {
  if (options.meshes.empty())
    throw UsageError(
        "--format shapenet-part needs --meshes SHAPENETCORE_FOLDER (the meshes the "
        "points were sampled from)");
  std::vector<PointSource> sources = list_points(dir);
  if (!options.taxonomy.empty()) {
    for (const std::string& t : options.taxonomy)
      if (std::none_of(sources.begin(), sources.end(),
                       [&](const PointSource& s) { return s.synset == t; }))
        throw InputError(dir.string(), "taxonomy id " + t, "no point files of this synset");
    sources.erase(
        std::remove_if(sources.begin(), sources.end(),
                       [&](const PointSource& s) { return !options.taxonomy.count(s.synset); }),
        sources.end());
  }
  std::set<std::string> synsets;
  for (const PointSource& s : sources) synsets.insert(s.synset);
  std::map<std::pair<std::string, std::string>, fs::path> mesh_of;
  for (const ShapeNetModel& m : list_shapenet(options.meshes, synsets))
    mesh_of[{m.synset, m.model}] = m.mesh;
  std::optional<NameMapTable> names;
  if (!options.names.empty()) names = read_name_map_csv(options.names, "label", "name");

  DatasetCollection out;
  Collection& c = out.collection;
  long total_faces = 0, total_ambiguous = 0, total_far = 0;
  json per_shape = json::array();
  std::map<std::string, int> model_count;
  for (const PointSource& s : sources) ++model_count[s.model];
  for (const PointSource& s : sources) {
    const auto found = mesh_of.find({s.synset, s.model});
    if (found == mesh_of.end())
      throw InputError(s.points.string(), "",
                       "no ShapeNetCore mesh for model " + s.model + " of synset " + s.synset +
                           " under " + options.meshes.string());
    const LabeledPoints lp =
        s.labels.empty() ? read_point_text(s.points) : read_pts_seg(s.points, s.labels);
    MeshFile mf = read_mesh_file(found->second);
    Shape& shape = mf.shape;
    shape.name = model_count[s.model] > 1 ? s.synset + "_" + s.model : s.model;
    const Eigen::MatrixXd points =
        options.align_bounding_box ? align_to_bounding_box(lp.points, shape.mesh) : lp.points;
    const double diagonal =
        (shape.mesh.V.colwise().maxCoeff() - shape.mesh.V.colwise().minCoeff()).norm();
    const LabelTransfer t =
        transfer_point_labels(shape.mesh, points, lp.labels, options.far_fraction * diagonal);
    std::map<int, int> mapped;
    for (Eigen::Index f = 0; f < t.labels.size(); ++f) {
      const int raw = t.labels[f];
      if (raw < 0 || mapped.count(raw)) continue;
      std::string name =
          synsets.size() > 1 ? s.synset + "_" + std::to_string(raw) : std::to_string(raw);
      if (names)
        if (const std::string* n = names->find(name)) name = *n;
      mapped[raw] = c.labels.add(name);
    }
    shape.labels = t.labels;
    for (Eigen::Index f = 0; f < shape.labels.size(); ++f)
      if (shape.labels[f] >= 0) shape.labels[f] = mapped.at(shape.labels[f]);
    const int nf = shape.num_faces();
    total_faces += nf;
    total_ambiguous += t.ambiguous;
    total_far += t.far;
    per_shape.push_back({{"shape", shape.name},
                         {"faces", nf},
                         {"points", lp.points.rows()},
                         {"ambiguous", t.ambiguous},
                         {"far", t.far}});
    out.meta[shape_meta_key(shape.name, "shapenet_synset")] = s.synset;
    if (shape.name != s.model) out.meta[shape_meta_key(shape.name, "shapenet_model_id")] = s.model;
    warn_mesh_check(found->second.string(), check_mesh(shape.mesh));
    c.shapes.push_back(std::move(shape));
    if (progress) progress->tick();
  }
  const auto categories = category_names(dir);
  const fs::path folder = dir.filename().empty() ? dir.parent_path() : dir;
  if (synsets.size() == 1) {
    const auto it = categories.find(*synsets.begin());
    c.family = it != categories.end() ? it->second : *synsets.begin();
  } else {
    c.family = folder.filename().string();
  }
  const auto fraction = [&](long n) {
    return total_faces ? static_cast<double>(n) / static_cast<double>(total_faces) : 0.0;
  };
  out.report = {{"format", "shapenet-part"},
                {"faces", total_faces},
                {"ambiguous_faces", total_ambiguous},
                {"ambiguous_fraction", fraction(total_ambiguous)},
                {"far_faces", total_far},
                {"far_fraction", fraction(total_far)},
                {"aligned_bounding_box", options.align_bounding_box},
                {"per_shape", per_shape}};
  return out;
}

}  // namespace partsynth
