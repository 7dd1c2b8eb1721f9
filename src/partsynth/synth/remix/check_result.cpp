// Tested by tests/synth/remix_checks_test.cpp (each remix check on built shapes).
#include "partsynth/synth/remix/check_result.h"

#include <cmath>

namespace partsynth {

CheckResult start_check(const char* name, double threshold, bool at_most) {
  CheckResult c;
  c.name = name;
  c.threshold = threshold;
  c.at_most = at_most;
  c.detail = nlohmann::json::array();
  return c;
}

void decide(CheckResult& c) {
  // NaN fails either comparison.
  c.pass = !c.applies || (c.at_most ? c.value <= c.threshold : c.value >= c.threshold);
}

nlohmann::json check_to_json(const CheckResult& c) {
  auto num = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  return {{"value", num(c.value)}, {"threshold", c.threshold}, {"rule", c.at_most ? "<=" : ">="},
          {"applies", c.applies},  {"pass", c.pass},           {"detail", c.detail}};
}

}  // namespace partsynth
