// Tested by tests/server/hostile_input_api_test.cpp (malformed bodies and paths answer 4xx JSON
// errors).
#include "server/http_json.h"

#include <charconv>

#include "partsynth/core/bounded_json.h"

namespace partsynth::server {

void send_json(httplib::Response& res, const nlohmann::json& body, int status) {
  res.status = status;
  // Invalid UTF-8 in a name (from a file) must not turn an answer into an exception.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                  "application/json; charset=utf-8");  // not compressed: see mime_type()
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, {{"error", message}, {"status", status}}, status);
}

nlohmann::json parse_json_body(const httplib::Request& req, bool allow_empty) {
  if (req.body.empty()) {
    if (allow_empty) return nlohmann::json::object();
    throw HttpError(400, "the request needs a JSON body");
  }
  nlohmann::json body;
  JsonProblem problem;
  if (!try_parse_bounded_json(req.body, body, problem))
    throw HttpError(400, "malformed JSON: " + problem.message);
  return body;
}

int index_in_path(const httplib::Request& req, size_t group) {
  const std::string s = req.matches.size() > group ? req.matches[group].str() : "";
  int value = -1;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || value < 0)
    throw HttpError(404, "no such index '" + s + "'");
  return value;
}

}  // namespace partsynth::server
