// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (the preparation line and JSON of
// `coanalyze`).
#include "partsynth/preparation_output.h"

#include <algorithm>
#include <cstdio>

namespace partsynth::cli {
namespace {

nlohmann::json report_json(const PreparationReport& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : preparation_counts()) j[c.name] = r.*c.field;
  for (const auto& m : preparation_measures()) j[m.name] = r.*m.field;
  return j;
}

/// Sums of the counts; largest_gap is the maximum, weld_tolerance 0 (per shape only).
PreparationReport total(const std::vector<PreparationReport>& reports) {
  PreparationReport t;
  for (const PreparationReport& r : reports) {
    for (const auto& c : preparation_counts()) t.*c.field += r.*c.field;
    t.largest_gap = std::max(t.largest_gap, r.largest_gap);
  }
  return t;
}

}  // namespace

std::string preparation_line(const std::vector<std::string>& names,
                             const std::vector<PreparationReport>& reports) {
  const PreparationReport t = total(reports);
  std::string line = "preparation: " + std::to_string(reports.size()) + " shapes; " + describe(t);
  if (!reports.empty()) {
    size_t worst = 0;
    for (size_t i = 1; i < reports.size(); ++i)
      if (reports[i].components_before > reports[worst].components_before) worst = i;
    if (worst < names.size())
      line += "; most components: " + names[worst] + " (" +
              std::to_string(reports[worst].components_before) + " -> " +
              std::to_string(reports[worst].components_after) + ")";
  }
  return line;
}

nlohmann::json preparation_json(const std::vector<std::string>& names,
                                const std::vector<PreparationReport>& reports) {
  nlohmann::json totals = report_json(total(reports));
  totals.erase("weld_tolerance");
  nlohmann::json shapes = nlohmann::json::array();
  for (size_t i = 0; i < reports.size(); ++i) {
    nlohmann::json j = report_json(reports[i]);
    j["name"] = i < names.size() ? names[i] : std::string();
    shapes.push_back(std::move(j));
  }
  return {{"totals", totals}, {"shapes", shapes}};
}

}  // namespace partsynth::cli
