// Tested by tests/coanalysis/features/compute_features_test.cpp (the features it stores; no test
// runs the command itself).

// `partsynth features DB`: per-face features of the co-analysis stage (thesis §4.2.1, §3.1.1),
// computed or read from the database's cache, with a per-feature summary.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/preparation_output.h"
#include "partsynth/store/database.h"
#include "partsynth/up_axis.h"
#include "partsynth/weights_option.h"

namespace partsynth::cli {
namespace {

struct FeaturesSettings {
  std::filesystem::path db;
  std::string weights;  ///< "agd=1,gc=0,…"
  std::string up = "y";
  bool json = false;
  FeatureOptions options;
};

/// --weights into options.weights (missing = 1), validated. @throws UsageError naming --weights.
void parse_weights(const std::string& text, FeatureOptions& o) {
  o.weights = parse_weights_option(text, o.weights);
  try {
    o.validate();
  } catch (const UsageError& e) {
    throw UsageError(std::string("--weights: ") + e.what());
  }
}

struct Summary {
  std::string name;
  int categories = 0;
  double min = 0, median = 0, max = 0;
};

std::vector<Summary> summarize(const std::vector<FaceFeatures>& all) {
  std::vector<Summary> out;
  if (all.empty()) return out;
  for (int c = 0; c < all[0].num_features(); ++c) {
    std::vector<double> v;
    for (const FaceFeatures& f : all)
      for (int i = 0; i < f.num_faces(); ++i) v.push_back(f.values(i, c));
    Summary s{all[0].names[c], all[0].categories[c]};
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      s.min = v.front(), s.max = v.back(), s.median = v[v.size() / 2];
    }
    out.push_back(s);
  }
  return out;
}

int run_features(FeaturesSettings s) {
  s.options.up = parse_up_axis(s.up);
  parse_weights(s.weights, s.options);
  Database db = Database::open(s.db);
  const auto t0 = std::chrono::steady_clock::now();
  FeatureCacheReport report;
  std::vector<FaceFeatures> features;
  {
    Progress progress("features", static_cast<long>(db.list_shapes().size()));
    features = load_or_compute_features(db, s.options, &progress, &report);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  long faces = 0;
  for (const FaceFeatures& f : features) faces += f.num_faces();
  const std::vector<Summary> sum = summarize(features);
  if (s.json) {
    nlohmann::json cols = nlohmann::json::array();
    for (const Summary& x : sum) {
      nlohmann::json c = {{"name", x.name}, {"min", x.min}, {"median", x.median}, {"max", x.max}};
      if (x.categories > 0) c["categories"] = x.categories;
      cols.push_back(c);
    }
    const nlohmann::json j = {
        {"database", s.db.string()},
        {"shapes", features.size()},
        {"faces", faces},
        {"computed", report.computed},
        {"cached", report.cached},
        {"seconds", seconds},
        {"settings", s.options.settings_key()},
        {"features", cols},
        {"preparation", preparation_json(report.shape_names, report.preparation)}};
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  std::printf("%s: features of %zu shapes (%ld faces): %d computed, %d cached, %.2f s\n",
              s.db.string().c_str(), features.size(), faces, report.computed, report.cached,
              seconds);
  std::printf("  %s\n", preparation_line(report.shape_names, report.preparation).c_str());
  std::printf("  %-8s %12s %12s %12s\n", "feature", "min", "median", "max");
  for (const Summary& x : sum) {
    if (x.categories > 0)
      std::printf("  %-8s %12.0f %12.0f %12.0f   (cluster index, %d clusters)\n", x.name.c_str(),
                  x.min, x.median, x.max, x.categories);
    else
      std::printf("  %-8s %12.4g %12.4g %12.4g\n", x.name.c_str(), x.min, x.median, x.max);
  }
  return k_ok;
}

}  // namespace

void add_features_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<FeaturesSettings>();
  CLI::App* cmd = root.add_subcommand(
      "features",
      "Per-face co-analysis features (thesis §4.2.1): AGD, Gaussian curvature, "
      "conformal factor, SDF, Shape Context, normal orientation, base distance; "
      "cached in the database");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_option(
      "--weights", s->weights,
      "Feature weights NAME=W,… (" + feature_name_list() + "; missing = 1, 0 = skip the feature)");
  cmd->add_option("--up", s->up, "Up axis of the shapes: x, y, z, -x, -y, -z")
      ->capture_default_str();
  cmd->add_option("--sdf-rays", s->options.sdf_rays, "SDF rays per face")->capture_default_str();
  cmd->add_option("--samples", s->options.geodesic_samples,
                  "Geodesic sample points (AGD sources, Shape Context points)")
      ->capture_default_str();
  cmd->add_option("--sc-clusters", s->options.sc_clusters, "Shape Context k-means clusters")
      ->capture_default_str();
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_features(*s); }; });
}

}  // namespace partsynth::cli
