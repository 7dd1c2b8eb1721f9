#pragma once
/// Parsing untrusted JSON text with a nesting-depth limit. nlohmann's parser itself is iterative,
/// but copying, comparing, dumping and destroying a document recurse once per level, so a
/// 500,000-deep array in 1 MiB overflows the stack later; the limit stops it before parsing.
/// Every failure (syntax, depth, a number outside the range of double) comes back as one message
/// with its position instead of an exception type the caller did not expect.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace partsynth {

/// Deepest nesting of arrays and objects accepted in any JSON text the program reads: request
/// bodies, synth scripts, manifests, glTF documents (extras included) and stored results. The
/// JSON partsynth writes itself nests at most 8 levels.
inline constexpr int k_max_json_depth = 64;

/// Why a JSON text was refused.
struct JsonProblem {
  size_t byte = 0;      ///< 0-based offset of the problem in the text; npos when unknown
  long line = 1;        ///< 1-based line of `byte`; 0 when unknown (number overflow)
  std::string message;  ///< e.g. "nested deeper than 64 levels", "syntax error while parsing …"
};

/// Offset of the first '[' or '{' that opens level max_depth + 1 (brackets inside strings, with
/// their escapes, do not count), or std::string_view::npos when the text never nests deeper.
/// Does not otherwise validate the text; linear time, no allocation.
size_t json_depth_exceeded_at(std::string_view text, int max_depth = k_max_json_depth);

/// Parse `text` into `out`. Returns false, leaving `out` unchanged and filling `problem`, for a
/// syntax error, nesting deeper than k_max_json_depth, or a number outside the range of double
/// (such as 1e999999 or a 400-digit integer).
bool try_parse_bounded_json(std::string_view text, nlohmann::json& out, JsonProblem& problem);

/// As try_parse_bounded_json, throwing InputError(file, "line N" (or "" when the position is
/// unknown), "invalid JSON: <message>").
nlohmann::json parse_bounded_json(std::string_view text, const std::string& file);

}  // namespace partsynth
