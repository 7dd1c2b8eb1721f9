#pragma once
// The per-shape preparation reports (coanalysis/preparation/) as the CLI prints them: one summary
// line over the collection and a JSON object with totals and one entry per shape.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "partsynth/coanalysis/preparation/preparation_report.h"

namespace partsynth::cli {

/// "preparation: 23 shapes; 0 vertices welded, …; components 154 -> 154 (…)" — sums over shapes,
/// plus the shape with the most components before preparation.
std::string preparation_line(const std::vector<std::string>& names,
                             const std::vector<PreparationReport>& reports);

/// {"totals": {...}, "shapes": [{"name": …, "vertices_welded": …, …}, …]}.
nlohmann::json preparation_json(const std::vector<std::string>& names,
                                const std::vector<PreparationReport>& reports);

}  // namespace partsynth::cli
