#pragma once
/// The outcome of one plausibility check of a remixed shape: the measured value, the threshold
/// it is held to and the details behind the value.
#include <nlohmann/json.hpp>
#include <string>

namespace partsynth {

struct CheckResult {
  std::string name;        ///< "contacts", "interpenetration", "standing", …
  double value = 0.0;      ///< what was measured (the check's doc says in which unit)
  double threshold = 0.0;  ///< the bound from the options
  bool at_most = true;     ///< pass when value <= threshold (false: when value >= threshold)
  bool applies = true;     ///< false: not checked for this collection (the check then passes)
  bool pass = true;
  nlohmann::json detail =
      nlohmann::json::object();  ///< per edge / pair values, the nearest shape …
};

/// A check named `name` against `threshold` (value <= threshold when at_most, else >=), value 0,
/// detail an empty array.
CheckResult start_check(const char* name, double threshold, bool at_most = true);

/// Set `pass` from value, threshold, at_most and applies.
void decide(CheckResult& check);

/// {"value", "threshold", "rule" ("<=" or ">="), "applies", "pass", "detail"}.
nlohmann::json check_to_json(const CheckResult& check);

}  // namespace partsynth
