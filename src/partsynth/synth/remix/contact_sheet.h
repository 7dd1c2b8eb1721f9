#pragma once
/// The static contact sheet of a remix (DIR/index.html): a grid of the kept shapes' thumbnails with
/// their sources, changed relations and check values, opening from disk (no script, no server).
#include <nlohmann/json.hpp>
#include <string>

namespace partsynth {

/// The page for remix.json's document `remix` (remix_to_json); thumbnails are thumbs/NAME.png and
/// each card links NAME.glb, both relative to the page.
std::string contact_sheet_html(const nlohmann::json& remix);

}  // namespace partsynth
