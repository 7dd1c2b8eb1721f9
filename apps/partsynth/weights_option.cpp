#include "partsynth/weights_option.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"

namespace partsynth::cli {

std::string feature_name_list() {
  std::string list;
  for (const auto& k : feature_names()) list += (list.empty() ? "" : ", ") + k;
  return list;
}

std::map<std::string, double> parse_weights_option(const std::string& text,
                                                   std::map<std::string, double> defaults) {
  std::map<std::string, double> w = std::move(defaults);
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw UsageError("--weights: expected NAME=VALUE, got '" + item + "'");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    const auto& known = feature_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw UsageError("--weights: unknown feature '" + name + "' (known: " + feature_name_list() +
                       ")");
    double v = 0;
    if (!parse_double(value, v))
      throw UsageError("--weights: '" + value + "' is not a number (feature " + name + ")");
    // isfinite first: an ordered comparison with a NaN raises FE_INVALID (a trap in test builds).
    if (!std::isfinite(v) || v < 0) throw UsageError("--weights: " + name + " must be >= 0");
    w[name] = v;
  }
  return w;
}

}  // namespace partsynth::cli
