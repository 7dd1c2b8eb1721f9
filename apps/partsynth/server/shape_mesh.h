#pragma once
/// The binary mesh (PSM1) of a collection shape with its labels and, when the loaded analysis
/// covers this very shape, its parts: GET /api/shapes/{index}/mesh, and the preview mesh a slider
/// answer can carry (session_routes.cpp).
#include <string>

#include "server/server.h"

namespace partsynth::server {

/// PSM1 bytes of collection shape `index` (database order); its name in `name` when given.
/// @throws HttpError 404 for an index past the end.
std::string collection_shape_psm1(const ServerState& state, int index, std::string* name = nullptr);

}  // namespace partsynth::server
