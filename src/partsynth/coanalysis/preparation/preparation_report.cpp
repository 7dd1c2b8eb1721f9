// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (the report of each step).
#include "partsynth/coanalysis/preparation/preparation_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace partsynth {
namespace {

constexpr std::string_view k_prefix = "prep1;";

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

bool PreparationReport::operator==(const PreparationReport& o) const {
  return encode_preparation_report(*this) == encode_preparation_report(o);
}

std::string describe(const PreparationReport& r) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%d vertices welded, %d degenerate + %d duplicate faces set aside, components %d "
                "-> %d (%d small absorbed -> %d), %d gaps bridged (largest %.2g%% of the "
                "diagonal), %d faces re-oriented",
                r.vertices_welded, r.degenerate_faces, r.duplicate_faces, r.components_before,
                r.components_welded, r.small_components_absorbed, r.components_after,
                r.gaps_bridged, 100.0 * r.largest_gap, r.faces_reoriented);
  return buf;
}

const std::vector<PreparationCount>& preparation_counts() {
  using R = PreparationReport;
  static const std::vector<PreparationCount> c{
      {"faces", &R::faces},
      {"vertices", &R::vertices},
      {"vertices_welded", &R::vertices_welded},
      {"degenerate_faces", &R::degenerate_faces},
      {"duplicate_faces", &R::duplicate_faces},
      {"components_before", &R::components_before},
      {"components_welded", &R::components_welded},
      {"components_after", &R::components_after},
      {"small_components_absorbed", &R::small_components_absorbed},
      {"gaps_bridged", &R::gaps_bridged},
      {"faces_reoriented", &R::faces_reoriented},
      {"orientation_conflicts", &R::orientation_conflicts}};
  return c;
}

const std::vector<PreparationMeasure>& preparation_measures() {
  static const std::vector<PreparationMeasure> m{
      {"weld_tolerance", &PreparationReport::weld_tolerance},
      {"largest_gap", &PreparationReport::largest_gap}};
  return m;
}

std::string encode_preparation_report(const PreparationReport& r) {
  std::string s(k_prefix);
  for (const auto& c : preparation_counts())
    s += std::string(c.name) + "=" + std::to_string(r.*c.field) + ";";
  for (const auto& m : preparation_measures())
    s += std::string(m.name) + "=" + num(r.*m.field) + ";";
  return s;
}

std::optional<PreparationReport> decode_preparation_report(std::string_view text) {
  if (text.size() > 4096 || text.substr(0, k_prefix.size()) != k_prefix) return std::nullopt;
  text.remove_prefix(k_prefix.size());
  std::map<std::string, std::string> kv;
  while (!text.empty()) {
    const size_t semi = text.find(';');
    if (semi == std::string_view::npos) return std::nullopt;
    const std::string_view item = text.substr(0, semi);
    const size_t eq = item.find('=');
    if (eq == std::string_view::npos) return std::nullopt;
    kv[std::string(item.substr(0, eq))] = std::string(item.substr(eq + 1));
    text.remove_prefix(semi + 1);
  }
  if (kv.size() != preparation_counts().size() + preparation_measures().size()) return std::nullopt;
  PreparationReport r;
  for (const auto& c : preparation_counts()) {
    const auto it = kv.find(c.name);
    if (it == kv.end()) return std::nullopt;
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (end == it->second.c_str() || *end != '\0' || v < 0 || v > 2000000000L) return std::nullopt;
    r.*c.field = static_cast<int>(v);
  }
  for (const auto& m : preparation_measures()) {
    const auto it = kv.find(m.name);
    if (it == kv.end()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v) || v < 0)
      return std::nullopt;
    r.*m.field = v;
  }
  return r;
}

}  // namespace partsynth
