#pragma once
/// Synthesis scripts: a JSON list of the steps a viewer would send (select shape, select edge,
/// set parameters, gizmo, best fit, copy, relabel, delete, exchange, export), replayed on a
/// session. docs/SCRIPT.md documents the format.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/session.h"

namespace partsynth {

/// One step: its position (0-based), operation and arguments (the step object itself).
struct ScriptStep {
  int index = 0;
  std::string op;
  nlohmann::json args;
};

/// A parsed and validated script.
struct Script {
  std::string file;  ///< for messages
  std::vector<ScriptStep> steps;
};

/// The operations a script may use, in documentation order.
const std::vector<std::string>& script_operations();

/// Parse and validate a script: {"steps": [ {"op": NAME, ...}, ... ]} (or a bare array of steps).
/// Every step must use a known operation with the documented fields and types (unknown fields
/// are errors, so typos do not pass silently).
/// @throws InputError(file, "step N (op)", problem) for malformed JSON, a step with an unknown
///         operation, missing or mistyped fields.
Script parse_script(const std::string& text, const std::string& file = "<script>");

/// Parse and validate one step object (what parse_script does for each element of "steps");
/// `index` is its position, for messages and the StepReport. A viewer sends steps one at a time
/// (`partsynth serve`, docs/API.md). @throws InputError(file, "step N (op)", problem).
ScriptStep parse_step(const nlohmann::json& step, int index = 0,
                      const std::string& file = "<script>");

/// Read and parse a script file. @throws InputError when unreadable or malformed.
Script load_script(const std::filesystem::path& path);

/// The shape that an export step will write (path relative to the runner's base folder).
using ScriptExport = std::pair<std::filesystem::path, SessionShape>;

/// What one step did (for printing or a viewer's log).
struct StepReport {
  int index = 0;
  std::string op;
  nlohmann::json result;  ///< e.g. the parameter edit, best fits, exchange quality
  std::vector<std::string> notices;
};

/// {"index", "op", "result", "notices"}: a step's report as `synth --json` and `serve` send it.
nlohmann::json step_report_to_json(const StepReport& report);

/// The outcome of a replay.
struct ScriptRun {
  std::vector<StepReport> steps;
  /// export steps, in order: where the shape of that moment goes (written by write_exports).
  std::vector<ScriptExport> exports;
};

/// Runs validated steps on a session one at a time, with the memory steps share: the fits of the
/// last best_fit step (for exchange's "best_fit": rank) and the exports collected so far.
/// run_script is a loop over run_step; `partsynth serve` calls it once per step it receives.
class ScriptRunner {
 public:
  /// Steps run on `session` (which must outlive the runner); `file` prefixes error messages and
  /// export paths are relative to `base_dir`.
  explicit ScriptRunner(Session& session, std::string file = "<script>",
                        std::filesystem::path base_dir = ".");

  /// Run one step. @throws UsageError("FILE: step N (op): problem") when the step cannot be
  /// applied; the session then holds the states up to the failing step.
  StepReport run_step(const ScriptStep& step);

  /// The ranked fits of the last best_fit step (empty before one).
  const std::vector<ShapeFit>& last_fits() const { return last_fits_; }
  /// The export steps run so far (moved out).
  std::vector<ScriptExport> take_exports() { return std::move(exports_); }

 private:
  Session& session_;
  std::string file_;
  std::filesystem::path base_dir_;
  std::vector<ShapeFit> last_fits_;
  std::vector<ScriptExport> exports_;
};

/// Replay `script` on `session`. Nothing is written: exports are collected in the result (with
/// the shape at that step). Paths of export steps are relative to `base_dir`.
/// @throws UsageError("FILE: step N (op): problem") for a step that cannot be applied (unknown
///         shape, parts that are not adjacent, no suitable donor …); the session then holds the
///         states up to the failing step.
ScriptRun run_script(Session& session, const Script& script,
                     const std::filesystem::path& base_dir = ".");

/// Write the collected exports (export_session_shape for each).
void write_exports(const ScriptRun& run, const CollectionContext& ctx);

}  // namespace partsynth
