#pragma once
/// JSON requests and responses of `partsynth serve` (docs/API.md "Conventions"): error bodies
/// {"error", "status"}, body size limits and JSON body parsing.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "server/http.h"

namespace partsynth::server {

/// Largest JSON request body (1 MiB) and mesh upload (64 MiB); larger ones are answered 413.
inline constexpr size_t k_json_body_limit = size_t{1} << 20;
inline constexpr size_t k_mesh_body_limit = size_t{64} << 20;

/// A request that is answered with an HTTP error status and a readable message.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Answer `body` as JSON with `status`.
void send_json(httplib::Response& res, const nlohmann::json& body, int status = 200);
/// Answer {"error": message, "status": status}.
void send_error(httplib::Response& res, int status, const std::string& message);

/// The request body as JSON. @throws HttpError 400 when it is not valid JSON (or empty and
/// `allow_empty` is false; an allowed empty body is {}).
nlohmann::json parse_json_body(const httplib::Request& req, bool allow_empty = false);

/// Match group `i` of the route pattern as a non-negative index. @throws HttpError 404.
int index_in_path(const httplib::Request& req, size_t group = 1);

}  // namespace partsynth::server
