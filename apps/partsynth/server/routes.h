#pragma once
/// The API routes of `partsynth serve` by concern (docs/API.md sections).
#include <nlohmann/json.hpp>
#include <string>

#include "server/router.h"
#include "server/server.h"

namespace partsynth::server {

/// /api/collection, /api/shapes/{index}/mesh, shape upload and delete, label painting and new
/// labels.
void add_collection_routes(Router& router, ServerState& state);
/// /api/sessions, /api/sessions/{id}, .../mesh, .../steps, .../export.
void add_session_routes(Router& router, ServerState& state);
/// /api/jobs, /api/jobs/{id} (GET, DELETE = cancel).
void add_job_routes(Router& router, ServerState& state);
/// /api/coanalysis/options and /api/shapes/{index}/features (coanalysis_routes.cpp).
void add_coanalysis_routes(Router& router, ServerState& state);
/// /api/remix/{job}, .../thumbs/{name}.png, .../{name}.glb (remix_routes.cpp).
void add_remix_routes(Router& router, ServerState& state);
/// Validate a POST /api/jobs body of kind "coanalyze" and start the job; returns its id.
/// @throws HttpError 400 naming a bad field, 409 when a job runs or there are no shapes.
std::string start_coanalysis_job(ServerState& state, const nlohmann::json& body);

}  // namespace partsynth::server
