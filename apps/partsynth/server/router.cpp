// Tested by tests/server/robustness_test.cpp (unknown paths and methods).
#include "server/router.h"

#include <cctype>
#include <charconv>
#include <exception>

#include "partsynth/core/error.h"

namespace partsynth::server {

void Router::guarded(const httplib::Request& req, httplib::Response& res, const Handler& fn) {
  try {
    fn(req, res);
  } catch (const HttpError& e) {
    send_error(res, e.status(), e.what());
  } catch (const InputError& e) {
    send_error(res, 400, e.what());
  } catch (const UsageError& e) {
    send_error(res, 422, e.what());
  } catch (const nlohmann::json::exception& e) {
    send_error(res, 400, std::string("bad request: ") + e.what());
  } catch (const std::exception& e) {
    send_error(res, 500, std::string("internal error: ") + e.what());
  } catch (...) {
    send_error(res, 500, "internal error");
  }
}

void Router::add(const std::string& method, const std::string& pattern, Handler handler,
                 size_t body_limit, BodyType body_type) {
  routes_->push_back({method, std::regex(pattern), body_limit, body_type});
  auto wrapped = [handler = std::move(handler), body_limit](const httplib::Request& req,
                                                            httplib::Response& res) {
    guarded(req, res, [&](const httplib::Request& r, httplib::Response& s) {
      if (r.body.size() > body_limit)
        throw HttpError(413, "the request body has " + std::to_string(r.body.size()) +
                                 " bytes, this endpoint takes at most " +
                                 std::to_string(body_limit));
      handler(r, s);
    });
  };
  if (method == "GET")
    http_.Get(pattern, wrapped);
  else if (method == "POST")
    http_.Post(pattern, wrapped);
  else if (method == "PUT")
    http_.Put(pattern, wrapped);
  else if (method == "DELETE")
    http_.Delete(pattern, wrapped);
  else
    throw PreconditionError("Router: unsupported method " + method);
}

namespace {

/// The media type of a Content-Type value: lowercase, without parameters ("; charset=utf-8").
std::string media_type(const std::string& content_type) {
  std::string t = content_type.substr(0, content_type.find(';'));
  const auto first = t.find_first_not_of(" \t");
  const auto last = t.find_last_not_of(" \t");
  t = first == std::string::npos ? "" : t.substr(first, last - first + 1);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t;
}

}  // namespace

Router::BodyCheck Router::body_check() const {
  return [routes = routes_](const httplib::Request& req) {
    const bool chunked = req.has_header("Transfer-Encoding");
    const std::string length_text = req.get_header_value("Content-Length");
    unsigned long long length = 0;
    if (!length_text.empty()) {
      const auto [end, ec] =
          std::from_chars(length_text.data(), length_text.data() + length_text.size(), length);
      if (ec != std::errc() || end != length_text.data() + length_text.size())
        throw HttpError(400, "Content-Length '" + length_text + "' is not a byte count");
    }
    if (!chunked && length == 0) return;  // no body: nothing to check
    const Route* route = nullptr;
    for (const Route& r : *routes)
      if (r.method == req.method && std::regex_match(req.path, r.pattern)) {
        route = &r;
        break;
      }
    if (!route) return;
    const bool json = route->body_type == BodyType::json;
    const char* wanted = json ? "application/json" : "application/octet-stream";
    const std::string given = req.get_header_value("Content-Type");
    if (media_type(given) != wanted)
      throw HttpError(
          415,
          req.method + " " + req.path + " takes " + (json ? "a JSON body" : "the file's bytes") +
              " with Content-Type: " + wanted + ", not " +
              (given.empty() ? "a body without a Content-Type" : "'" + given.substr(0, 100) + "'"));
    if (length > route->body_limit)
      throw HttpError(413, "the request body has " + std::to_string(length) +
                               " bytes, this endpoint takes at most " +
                               std::to_string(route->body_limit));
  };
}

void Router::finish(std::function<bool(const httplib::Request&, httplib::Response&)> static_get) {
  auto unmatched = [routes = routes_](const httplib::Request& req, httplib::Response& res) {
    std::string allowed;
    for (const Route& r : *routes)
      if (std::regex_match(req.path, r.pattern) && allowed.find(r.method) == std::string::npos)
        allowed += (allowed.empty() ? "" : ", ") + r.method;
    if (!allowed.empty()) {
      res.set_header("Allow", allowed);
      send_error(res, 405,
                 req.method + " is not allowed on " + req.path + " (allowed: " + allowed + ")");
    } else {
      send_error(res, 404, "not found: " + req.path);
    }
  };
  http_.Get(".*", [static_get, unmatched](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, [&](const httplib::Request& r, httplib::Response& s) {
      if (!static_get(r, s)) unmatched(r, s);
    });
  });
  using Register =
      httplib::Server& (httplib::Server::*)(const std::string&, httplib::Server::Handler);
  for (Register reg :
       std::initializer_list<Register>{&httplib::Server::Post, &httplib::Server::Put,
                                       &httplib::Server::Delete, &httplib::Server::Patch})
    (http_.*reg)(".*", [unmatched](const httplib::Request& req, httplib::Response& res) {
      guarded(req, res, unmatched);
    });
}

}  // namespace partsynth::server
