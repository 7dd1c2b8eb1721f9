#pragma once
/// The field types of synthesis-script steps (docs/SCRIPT.md) and the readers of their values:
/// each step kind (script_steps.h) declares its fields with these types, parse_step checks every
/// field's type before a step runs, and the handlers read the checked values with the readers.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace partsynth {

/// What a step field holds.
enum class FieldType {
  string,   ///< a string
  ref,      ///< a part: index >= 0, a label name or "last"
  number,   ///< a finite number
  integer,  ///< an integer
  boolean,  ///< true or false
  numbers,  ///< one or two numbers (parameter values)
  vec3,     ///< three numbers
  rotate,   ///< {"axis": [x, y, z], "degrees": a} or "radians"
  refpair,  ///< "P:Q" or [P, Q]
  strings,  ///< a non-empty array of strings
  matrix4   ///< 16 finite numbers, a column-major 4×4 matrix
};

/// A field of a step kind's schema.
struct Field {
  FieldType type;
  bool required = false;
};

/// The fields of a step kind by name.
using StepFields = std::map<std::string, Field>;

/// "" when `value` has type `type`, else the problem ("must be a string", …).
std::string field_type_problem(const nlohmann::json& value, FieldType type);

/// A ref field's value as text: a label name, "last" or the index in decimal.
std::string ref_text(const nlohmann::json& ref);

/// The two refs of a refpair field.
std::pair<std::string, std::string> ref_pair(const nlohmann::json& refpair);

/// A numbers field as a vector.
Eigen::VectorXd numbers_value(const nlohmann::json& numbers);

/// A vec3 field as a vector.
Eigen::Vector3d vec3_value(const nlohmann::json& vec3);

/// The rotation of the step's optional "rotate" field (identity when absent).
/// @throws UsageError when the axis is zero.
Eigen::Matrix3d rotate_value(const nlohmann::json& step);

/// A matrix4 field as a matrix (its 16 numbers column-major).
Eigen::Matrix4d matrix4_value(const nlohmann::json& matrix4);

}  // namespace partsynth
