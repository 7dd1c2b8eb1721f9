// Tested by tests/server/coanalysis_api_test.cpp (the coanalyze job over HTTP).
#include "server/coanalysis_job.h"

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "partsynth/store/database.h"
#include "server/progress_watch.h"

namespace partsynth::server {
namespace {

/// The job-progress range and the message of each coanalyze_database step.
struct StepRange {
  double from, to;
  const char* what;
};

const std::map<std::string, StepRange>& step_ranges() {
  static const std::map<std::string, StepRange> r{
      {"features", {0.05, 0.4, "features"}},
      {"segment", {0.4, 0.6, "segmentation"}},
      {"cluster", {0.6, 0.7, "clustering the segments"}},
      {"refine", {0.7, 0.9, "refinement"}},
      {"write", {0.9, 0.9, "writing the labels"}}};
  return r;
}

}  // namespace

void run_coanalysis_job(ServerState& state, const CoanalysisOptions& options,
                        JobProgress& progress) {
  Database db = state.collection.open();
  progress.report(0.0, "loading the shapes");
  std::unique_ptr<ProgressWatch> watch;
  CoanalysisSteps steps;
  steps.begin = [&](const std::string& name, const Progress& counter) {
    progress.check_cancelled();  // between steps; "write" is the last chance
    const StepRange range = step_ranges().at(name);
    progress.report(range.from, range.what);
    if (counter.total() <= 0) return;
    // Per shape counted: "features: 12/30 shapes" while the engine loops.
    // A cancel is not passed on to the step's counter (ForwardCancel): the feature loop's
    // bodies run nested TBB loops (agd_feature), which TBB cancels silently when a sibling body
    // throws, so they would go on with half-computed data. The job stops at the next step.
    watch = std::make_unique<ProgressWatch>(
        counter,
        [&progress, range](long count, long total) {
          const double f =
              total > 0 ? std::min(1.0, static_cast<double>(count) / static_cast<double>(total))
                        : 1.0;
          progress.report(range.from + (range.to - range.from) * f,
                          std::string(range.what) + ": " + std::to_string(std::min(count, total)) +
                              "/" + std::to_string(total));
        },
        state.progress_interval);
  };
  steps.end = [&](const std::string&) { watch.reset(); };
  CoanalyzeReport r;
  // One transaction for the whole job: the feature and segmentation caches the steps store are
  // rolled back with the labels on a cancel or a failure, so the database is left as it was.
  db.transaction([&] {
    r = coanalyze_database(db, options, /*show_progress=*/false, steps);
    watch.reset();
    progress.check_cancelled();
  });
  watch.reset();
  state.collection.shapes_changed();
  progress.report(1.0, std::to_string(r.num_labels) + " labels written to " +
                           std::to_string(r.shapes) +
                           " shapes: " + describe_label_diagnostics(r.diagnostics));
}

}  // namespace partsynth::server
