#pragma once
/// Small, allocation-free helpers for the hand-written text parsers (OFF, PLY ascii, OBJ checks,
/// .seg, CSV): line iteration, whitespace tokens and exact number parsing with std::from_chars.
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#include "partsynth/core/parse_number.h"

namespace partsynth::text {

/// True for the blanks that separate tokens inside a line (not '\n').
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Iterates the lines of a buffer ('\n' separated; a trailing '\r' stays in the line and counts
/// as a blank). line_no() is the 1-based number of the line last returned.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}
  /// Next line without its '\n'; false at the end of the buffer.
  bool next(std::string_view& line) {
    if (p_ >= end_) return false;
    const char* nl =
        static_cast<const char*>(std::memchr(p_, '\n', static_cast<size_t>(end_ - p_)));
    const char* e = nl ? nl : end_;
    line = std::string_view(p_, static_cast<size_t>(e - p_));
    p_ = nl ? nl + 1 : end_;
    ++line_no_;
    return true;
  }
  long line_no() const { return line_no_; }
  /// Pointer to the first byte after the last returned line.
  const char* position() const { return p_; }

 private:
  const char* p_;
  const char* end_;
  long line_no_ = 0;
};

/// Whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : p_(line.data()), e_(line.data() + line.size()) {}
  /// Next token; false when only blanks remain.
  bool next(std::string_view& tok) {
    while (p_ < e_ && is_blank(*p_)) ++p_;
    if (p_ >= e_) return false;
    const char* s = p_;
    while (p_ < e_ && !is_blank(*p_)) ++p_;
    tok = std::string_view(s, static_cast<size_t>(p_ - s));
    return true;
  }
  /// The rest of the line after the current position, blanks trimmed at both ends.
  std::string_view rest() {
    while (p_ < e_ && is_blank(*p_)) ++p_;
    const char* e = e_;
    while (e > p_ && is_blank(e[-1])) --e;
    return std::string_view(p_, static_cast<size_t>(e - p_));
  }

 private:
  const char* p_;
  const char* e_;
};

/// `s` without leading/trailing blanks.
inline std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && (is_blank(s[b]) || s[b] == '\n')) ++b;
  while (e > b && (is_blank(s[e - 1]) || s[e - 1] == '\n')) --e;
  return s.substr(b, e - b);
}

/// `s` cut at the first '#' (comment), for formats with '#' comments.
inline std::string_view strip_comment(std::string_view s) {
  const void* h = std::memchr(s.data(), '#', s.size());
  return h ? s.substr(0, static_cast<size_t>(static_cast<const char*>(h) - s.data())) : s;
}

// Whole-token number parsing, shared with the command line: core/parse_number.h.
using partsynth::parse_double;
using partsynth::parse_int;

/// A token quoted for messages, shortened to 40 characters.
inline std::string quoted(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  if (tok.size() > 40) s += "...";
  return "'" + s + "'";
}

/// Shortest text that reads back as exactly `v` (std::to_chars), appended to `out`.
inline void append_double(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// Decimal text of `v`, appended to `out`.
inline void append_int(std::string& out, long long v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace partsynth::text
