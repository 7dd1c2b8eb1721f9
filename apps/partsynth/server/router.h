#pragma once
/// Routes of `partsynth serve` over httplib: every handler runs inside one error boundary that
/// answers a JSON error (docs/API.md "Conventions") and never lets an exception reach the
/// server; bodies over a route's limit are 413 and bodies of another media type than the
/// route's are 415 (checked before the body is read, see body_check); a known path with another
/// method is 405 and an unknown one goes to the fallback (static files) or 404.
#include <cstddef>
#include <functional>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "server/http.h"

#include "server/http_json.h"

namespace partsynth::server {

/// What a route takes as its request body.
enum class BodyType {
  json,    ///< Content-Type: application/json
  octets,  ///< Content-Type: application/octet-stream (a file's bytes)
};

class Router {
 public:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
  /// Checks a request's headers against its route's body rules; throws HttpError.
  using BodyCheck = std::function<void(const httplib::Request&)>;

  explicit Router(httplib::Server& http) : http_(http) {}

  /// Register `handler` for `method` ("GET", "POST", "PUT", "DELETE") and the path regex
  /// `pattern` (httplib syntax: the whole path must match; groups land in req.matches). A
  /// request body must be of `body_type` and at most `body_limit` bytes.
  void add(const std::string& method, const std::string& pattern, Handler handler,
           size_t body_limit = k_json_body_limit, BodyType body_type = BodyType::json);

  /// The check of a request's declared body against its route, for the pre-routing stage
  /// (before httplib reads the body): a non-empty body (Content-Length > 0 or chunked) whose
  /// Content-Type is not the route's → HttpError 415 naming both; a Content-Length over the
  /// route's limit → 413. Requests no route matches pass (they become 404 / 405).
  BodyCheck body_check() const;

  /// Register the catch-alls, after every route: GET/HEAD try `static_get` (which returns false
  /// when it has no such file), then 405 for a path another method knows, else 404.
  void finish(std::function<bool(const httplib::Request&, httplib::Response&)> static_get);

  /// Run `fn` inside the error boundary: HttpError → its status, InputError and JSON type
  /// errors → 400, UsageError → 422, anything else → 500.
  static void guarded(const httplib::Request& req, httplib::Response& res, const Handler& fn);

 private:
  struct Route {
    std::string method;
    std::regex pattern;
    size_t body_limit;
    BodyType body_type;
  };
  httplib::Server& http_;
  /// Shared with the catch-all handlers, which outlive this object.
  std::shared_ptr<std::vector<Route>> routes_ = std::make_shared<std::vector<Route>>();
};

}  // namespace partsynth::server
