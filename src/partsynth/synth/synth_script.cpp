#include "partsynth/synth/synth_script.h"

#include <fstream>
#include <sstream>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/synth/export_session_shape.h"
#include "partsynth/synth/script_steps.h"

namespace partsynth {

using nlohmann::json;

const std::vector<std::string>& script_operations() {
  static const std::vector<std::string> ops = [] {
    std::vector<std::string> out;
    for (const StepKind& k : step_kinds()) out.push_back(k.op);
    return out;
  }();
  return ops;
}

Script parse_script(const std::string& text, const std::string& file) {
  json doc;
  JsonProblem problem;
  if (!try_parse_bounded_json(text, doc, problem))
    throw InputError(file, problem.line > 0 ? "line " + std::to_string(problem.line) : "",
                     "not valid JSON: " + problem.message);
  const json* steps = &doc;
  if (doc.is_object()) {
    for (auto it = doc.begin(); it != doc.end(); ++it)
      if (it.key() != "steps" && it.key() != "comment" && it.key() != "version")
        throw InputError(file, "",
                         "unknown top-level field '" + it.key() + "' (expected \"steps\")");
    if (!doc.contains("steps")) throw InputError(file, "", "missing \"steps\": [...]");
    steps = &doc["steps"];
  }
  if (!steps->is_array()) throw InputError(file, "", "\"steps\" must be an array of step objects");
  Script script;
  script.file = file;
  for (size_t i = 0; i < steps->size(); ++i)
    script.steps.push_back(parse_step((*steps)[i], static_cast<int>(i), file));
  return script;
}

ScriptStep parse_step(const json& st, int index, const std::string& file) {
  const std::string where = "step " + std::to_string(index);
  if (!st.is_object() || !st.contains("op") || !st["op"].is_string())
    throw InputError(file, where, "a step must be an object with \"op\": NAME");
  const std::string op = st["op"].get<std::string>();
  const std::string element = where + " (" + op + ")";
  const StepKind* kind = find_step_kind(op);
  if (!kind) {
    std::string known;
    for (const auto& name : script_operations()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(file, element, "unknown operation '" + op + "' (known: " + known + ")");
  }
  for (auto f = st.begin(); f != st.end(); ++f) {
    if (f.key() == "op" || f.key() == "comment") continue;
    const auto fi = kind->fields.find(f.key());
    if (fi == kind->fields.end())
      throw InputError(file, element, "unknown field '" + f.key() + "'");
    const std::string problem = field_type_problem(f.value(), fi->second.type);
    if (!problem.empty()) throw InputError(file, element, "'" + f.key() + "' " + problem);
  }
  for (const auto& [name, field] : kind->fields)
    if (field.required && !st.contains(name))
      throw InputError(file, element, "missing '" + name + "'");
  const std::string problem = kind->check(st);
  if (!problem.empty()) throw InputError(file, element, problem);
  return {index, op, st};
}

Script load_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the script");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path.string());
}

ScriptRunner::ScriptRunner(Session& session, std::string file, std::filesystem::path base_dir)
    : session_(session), file_(std::move(file)), base_dir_(std::move(base_dir)) {}

StepReport ScriptRunner::run_step(const ScriptStep& step) {
  StepReport rep;
  rep.index = step.index;
  rep.op = step.op;
  const StepKind* kind = find_step_kind(step.op);
  const std::string where = file_ + ": step " + std::to_string(step.index) + " (" + step.op + ")";
  if (!kind) throw UsageError(where + ": unknown operation");
  StepState state{session_, base_dir_, last_fits_, exports_};
  try {
    kind->run(state, step.args, rep);
  } catch (const UsageError& e) {
    throw UsageError(where + ": " + e.what());
  } catch (const InputError& e) {
    throw UsageError(where + ": " + e.what());
  }
  return rep;
}

nlohmann::json step_report_to_json(const StepReport& r) {
  return {{"index", r.index}, {"op", r.op}, {"result", r.result}, {"notices", r.notices}};
}

ScriptRun run_script(Session& session, const Script& script,
                     const std::filesystem::path& base_dir) {
  ScriptRunner runner(session, script.file, base_dir);
  ScriptRun run;
  for (const ScriptStep& step : script.steps) run.steps.push_back(runner.run_step(step));
  run.exports = runner.take_exports();
  return run;
}

void write_exports(const ScriptRun& run, const CollectionContext& ctx) {
  for (const auto& [path, shape] : run.exports) export_session_shape(path, shape, ctx);
}

}  // namespace partsynth
