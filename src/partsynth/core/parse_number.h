#pragma once
/// Whole-text number parsing (std::from_chars: exact, locale-independent, no exceptions), the one
/// place the file readers and the command-line options turn text into numbers.
#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace partsynth {

/// Parse the whole text as an integer (leading '+' allowed). False when it is not an integer or
/// out of Int's range.
template <class Int>
inline bool parse_int(std::string_view s, Int& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// Parse the whole text as a double (leading '+' allowed; "nan"/"inf" parse and are reported by
/// the caller as non-finite). False when it is not a number or out of range.
inline bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) return false;
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// The integer the whole text spells, or nullopt (parse_int).
template <class Int = long>
inline std::optional<Int> to_int(std::string_view s) {
  Int v{};
  if (!parse_int(s, v)) return std::nullopt;
  return v;
}

/// The number the whole text spells, or nullopt (parse_double).
inline std::optional<double> to_double(std::string_view s) {
  double v = 0;
  if (!parse_double(s, v)) return std::nullopt;
  return v;
}

}  // namespace partsynth
