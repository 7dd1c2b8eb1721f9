#include "partsynth/coanalysis/evaluation/label_diagnostics.h"

#include <cstdio>

#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/core/error.h"

namespace partsynth {
namespace {

std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * share);
  return buf;
}

}  // namespace

LabelDiagnostics diagnose_labels(const std::vector<Shape>& shapes,
                                 const std::vector<std::vector<int>>& labels,
                                 const std::vector<std::string>& names,
                                 const LabelDiagnosticsOptions& options) {
  if (labels.size() != shapes.size())
    throw PreconditionError("label diagnostics: " + std::to_string(labels.size()) +
                            " labelings for " + std::to_string(shapes.size()) + " shapes");
  const size_t k = names.size();
  const auto areas = collection_face_areas(shapes);
  std::vector<double> label_area(k, 0.0);
  std::vector<int> label_shapes(k, 0);
  double total_area = 0;
  LabelDiagnostics d;
  for (size_t s = 0; s < shapes.size(); ++s) {
    if (labels[s].size() != static_cast<size_t>(shapes[s].num_faces()))
      throw PreconditionError("label diagnostics: shape " + shapes[s].name + ": " +
                              std::to_string(labels[s].size()) + " labels for " +
                              std::to_string(shapes[s].num_faces()) + " faces");
    std::vector<double> a(k, 0.0);
    double shape_area = 0;
    for (size_t f = 0; f < labels[s].size(); ++f) {
      const int l = labels[s][f];
      if (l < 0 || static_cast<size_t>(l) >= k)
        throw PreconditionError("label diagnostics: shape " + shapes[s].name + " face " +
                                std::to_string(f) + ": label " + std::to_string(l) +
                                " outside 0.." + std::to_string(k) + "-1");
      a[static_cast<size_t>(l)] += areas[s][static_cast<Eigen::Index>(f)];
      shape_area += areas[s][static_cast<Eigen::Index>(f)];
    }
    int distinct = 0;
    for (size_t l = 0; l < k; ++l) {
      label_area[l] += a[l];
      if (a[l] > 0) ++distinct;
      if (shape_area > 0 ? a[l] >= options.presence_share * shape_area : a[l] > 0)
        ++label_shapes[l];
    }
    total_area += shape_area;
    if (distinct <= 1 && k >= 2 && !labels[s].empty()) {
      ++d.single_label_shapes;
      if (d.single_label_examples.size() < 5) d.single_label_examples.push_back(shapes[s].name);
    }
  }
  const int n = static_cast<int>(shapes.size());
  for (size_t l = 0; l < k; ++l) {
    LabelStatistics st;
    st.name = names[l];
    st.shapes = label_shapes[l];
    st.shape_share = n > 0 ? static_cast<double>(st.shapes) / n : 0.0;
    st.area_share = total_area > 0 ? label_area[l] / total_area : 0.0;
    d.labels.push_back(st);
    if (k >= 2 && st.area_share > options.dominant_area_share) ++d.dominant_labels;
    if (st.shapes <= options.rare_shapes && 2 * st.shapes < n) ++d.rare_labels;
    if (k >= 2 && st.area_share > options.dominant_area_share)
      d.warnings.push_back("label " + st.name + " covers " + percent(st.area_share) +
                           " of the collection's area: the co-analysis found almost no parts");
    if (st.shapes <= options.rare_shapes && 2 * st.shapes < n)
      d.warnings.push_back("label " + st.name + " is present in only " + std::to_string(st.shapes) +
                           " of " + std::to_string(n) +
                           " shapes: no correspondence across the collection");
  }
  if (d.single_label_shapes > 0) {
    std::string ex;
    for (const auto& e : d.single_label_examples) ex += (ex.empty() ? "" : ", ") + e;
    d.warnings.push_back(
        std::to_string(d.single_label_shapes) + " of " + std::to_string(n) +
        " shapes have a single label (" + ex +
        (d.single_label_shapes > static_cast<int>(d.single_label_examples.size()) ? ", ..." : "") +
        ")");
  }
  return d;
}

std::string describe_label_diagnostics(const LabelDiagnostics& d) {
  std::string out;
  for (const auto& l : d.labels)
    out += (out.empty() ? "" : "; ") + l.name + " in " + percent(l.shape_share) +
           " of the shapes, " + percent(l.area_share) + " of the area";
  if (d.degenerate()) {
    out += " — degenerate result: ";
    for (size_t i = 0; i < d.warnings.size(); ++i) out += (i ? "; " : "") + d.warnings[i];
  }
  return out;
}

bool became_degenerate(const LabelDiagnostics& before, const LabelDiagnostics& after,
                       int num_shapes) {
  return after.dominant_labels > before.dominant_labels || after.rare_labels > before.rare_labels ||
         after.single_label_shapes > before.single_label_shapes + 0.05 * num_shapes;
}

}  // namespace partsynth
