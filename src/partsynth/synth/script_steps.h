#pragma once
/// The step kinds of a synthesis script (docs/SCRIPT.md), each its schema (fields and the rules
/// between them) next to its handler (what the step does on a session). parse_step checks a step
/// against its kind's schema; ScriptRunner::run_step calls its kind's handler.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "partsynth/explore/session.h"
#include "partsynth/synth/script_fields.h"
#include "partsynth/synth/synth_script.h"

namespace partsynth {

/// What a handler works on: the session and the memory steps share (ScriptRunner's).
struct StepState {
  Session& session;
  const std::filesystem::path& base_dir;  ///< relative export paths start here
  std::vector<ShapeFit>& last_fits;       ///< the fits of the last best_fit step
  std::vector<ScriptExport>& exports;     ///< the export steps run so far
};

/// One kind of step.
struct StepKind {
  std::string op;
  StepFields fields;
  /// The rules between fields (exactly one of …, value ranges) of a step whose field types are
  /// already checked: "" or the problem.
  std::string (*check)(const nlohmann::json& step);
  /// Apply a checked step; fills the report's result and notices.
  /// @throws UsageError (or InputError) when the step cannot be applied to the session's state.
  void (*run)(StepState& state, const nlohmann::json& step, StepReport& report);
};

/// Every step kind, in documentation order.
const std::vector<StepKind>& step_kinds();

/// The kind called `op`, or nullptr.
const StepKind* find_step_kind(const std::string& op);

}  // namespace partsynth
