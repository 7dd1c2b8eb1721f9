#pragma once
/// The API routes of `partsynth serve` by concern (docs/API.md sections).
#include "server/router.h"
#include "server/server.h"

namespace partsynth::server {

/// /api/collection, /api/shapes/{index}/mesh, shape upload and delete, label painting and new
/// labels (and the co-analysis endpoints still to come: 501).
void add_collection_routes(Router& router, ServerState& state);
/// /api/sessions, /api/sessions/{id}, .../mesh, .../steps, .../export.
void add_session_routes(Router& router, ServerState& state);
/// /api/jobs, /api/jobs/{id}.
void add_job_routes(Router& router, ServerState& state);

}  // namespace partsynth::server
