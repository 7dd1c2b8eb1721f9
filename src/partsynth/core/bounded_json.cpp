#include "partsynth/core/bounded_json.h"

#include <algorithm>

#include "partsynth/core/error.h"
#include "partsynth/core/held_fp_environment.h"

namespace partsynth {
namespace {

long line_of(std::string_view text, size_t byte) {
  const size_t end = std::min(byte, text.size());
  return 1 +
         static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string plain_message(const char* what) {
  std::string s(what);
  if (!s.empty() && s.front() == '[') {
    const size_t close = s.find("] ");
    if (close != std::string::npos) s.erase(0, close + 2);
  }
  return s;
}

}  // namespace

size_t json_depth_exceeded_at(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;  // unbalanced text is the parser's to report
    }
  }
  return std::string_view::npos;
}

bool try_parse_bounded_json(std::string_view text, nlohmann::json& out, JsonProblem& problem) {
  const size_t deep = json_depth_exceeded_at(text);
  if (deep != std::string_view::npos) {
    problem.byte = deep;
    problem.line = line_of(text, deep);
    problem.message = "nested deeper than " + std::to_string(k_max_json_depth) +
                      " levels of arrays and objects (at line " + std::to_string(problem.line) +
                      ")";
    return false;
  }
  try {
    // An out-of-range number makes strtod raise FE_OVERFLOW by design before nlohmann refuses
    // it ("number overflow"): no trap, no flag left behind.
    const HeldFpEnvironment held;
    out = nlohmann::json::parse(text.begin(), text.end());
    return true;
  } catch (const nlohmann::json::parse_error& e) {
    problem.byte = e.byte > 0 ? e.byte - 1 : 0;  // nlohmann counts from 1
    problem.message = plain_message(e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // Only number overflow ("number overflow parsing '1e999999'"); it carries no position.
    problem.byte = std::string_view::npos;
    problem.line = 0;
    problem.message = plain_message(e.what()) + " (numbers must fit a double)";
    return false;
  } catch (const nlohmann::json::exception& e) {
    problem.byte = std::string_view::npos;
    problem.line = 0;
    problem.message = plain_message(e.what());
    return false;
  }
  problem.line = line_of(text, problem.byte);
  return false;
}

nlohmann::json parse_bounded_json(std::string_view text, const std::string& file) {
  nlohmann::json j;
  JsonProblem p;
  if (!try_parse_bounded_json(text, j, p))
    throw InputError(file, p.line > 0 ? "line " + std::to_string(p.line) : "",
                     "invalid JSON: " + p.message);
  return j;
}

}  // namespace partsynth
