// Tested by tests/synth/synth_script_test.cpp (field errors naming the step).
#include "partsynth/synth/script_fields.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "partsynth/core/error.h"
#include "partsynth/explore/similarity.h"

namespace partsynth {
namespace {

using nlohmann::json;

bool is_ref(const json& v) {
  return (v.is_number_integer() && v.get<long>() >= 0) ||
         (v.is_string() && !v.get<std::string>().empty());
}

bool all_numbers(const json& v) {
  return std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); });
}

bool is_vec3(const json& v) { return v.is_array() && v.size() == 3 && all_numbers(v); }

}  // namespace

std::string field_type_problem(const json& v, FieldType t) {
  switch (t) {
    case FieldType::string:
      return v.is_string() ? "" : "must be a string";
    case FieldType::ref:
      return is_ref(v) ? "" : "must be a part index (>= 0), a label name or \"last\"";
    case FieldType::number:
      return v.is_number() && std::isfinite(v.get<double>()) ? "" : "must be a number";
    case FieldType::integer:
      return v.is_number_integer() ? "" : "must be an integer";
    case FieldType::boolean:
      return v.is_boolean() ? "" : "must be true or false";
    case FieldType::numbers:
      return v.is_array() && (v.size() == 1 || v.size() == 2) && all_numbers(v)
                 ? ""
                 : "must be an array of one or two numbers";
    case FieldType::vec3:
      return is_vec3(v) ? "" : "must be an array of three numbers";
    case FieldType::rotate:
      return v.is_object() && v.contains("axis") && is_vec3(v["axis"]) &&
                     ((v.contains("degrees") && v["degrees"].is_number()) ||
                      (v.contains("radians") && v["radians"].is_number())) &&
                     v.size() == 2
                 ? ""
                 : "must be {\"axis\": [x, y, z], \"degrees\": a} (or \"radians\")";
    case FieldType::refpair:
      if (v.is_string()) {
        const std::string s = v.get<std::string>();
        const auto c = s.find(':');
        return c != std::string::npos && c > 0 && c + 1 < s.size() ? ""
                                                                   : "must be \"P:Q\" or [P, Q]";
      }
      return v.is_array() && v.size() == 2 && is_ref(v[0]) && is_ref(v[1])
                 ? ""
                 : "must be \"P:Q\" or [P, Q]";
    case FieldType::matrix4:
      return v.is_array() && v.size() == 16 &&
                     std::all_of(v.begin(), v.end(),
                                 [](const json& x) {
                                   return x.is_number() && std::isfinite(x.get<double>());
                                 })
                 ? ""
                 : "must be an array of 16 numbers (a 4x4 matrix, column-major)";
    case FieldType::strings:
      return v.is_array() && !v.empty() &&
                     std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); })
                 ? ""
                 : "must be a non-empty array of strings";
  }
  return "";
}

std::string ref_text(const json& v) {
  return v.is_string() ? v.get<std::string>() : std::to_string(v.get<long>());
}

std::pair<std::string, std::string> ref_pair(const json& v) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    const auto c = s.find(':');
    return {s.substr(0, c), s.substr(c + 1)};
  }
  return {ref_text(v[0]), ref_text(v[1])};
}

Eigen::VectorXd numbers_value(const json& v) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) y[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  return y;
}

Eigen::Vector3d vec3_value(const json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Eigen::Matrix3d rotate_value(const json& step) {
  if (!step.contains("rotate")) return Eigen::Matrix3d::Identity();
  const json& r = step["rotate"];
  const double angle = r.contains("degrees") ? r["degrees"].get<double>() * std::numbers::pi / 180.0
                                             : r["radians"].get<double>();
  const Eigen::Vector3d axis = vec3_value(r["axis"]);
  if (!(axis.norm() > 0)) throw UsageError("rotate: the axis must not be zero");
  return axis_angle_rotation(axis, angle);
}

Eigen::Matrix4d matrix4_value(const json& m) {
  Eigen::Matrix4d M;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) M(r, c) = m[static_cast<size_t>(4 * c + r)].get<double>();
  return M;
}

}  // namespace partsynth
