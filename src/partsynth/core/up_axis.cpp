#include "partsynth/core/up_axis.h"

#include "partsynth/core/error.h"

namespace partsynth {

Eigen::Vector3d parse_up_axis(const std::string& s) {
  const double sign = !s.empty() && s[0] == '-' ? -1.0 : 1.0;
  const std::string a = !s.empty() && (s[0] == '-' || s[0] == '+') ? s.substr(1) : s;
  if (a == "x") return sign * Eigen::Vector3d::UnitX();
  if (a == "y") return sign * Eigen::Vector3d::UnitY();
  if (a == "z") return sign * Eigen::Vector3d::UnitZ();
  throw UsageError("--up must be one of x, y, z, -x, -y, -z (got '" + s + "')");
}

}  // namespace partsynth
