#include "server/router.h"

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
                 size_t body_limit) {
  routes_->push_back({method, std::regex(pattern)});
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
  if (method == "GET") http_.Get(pattern, wrapped);
  else if (method == "POST") http_.Post(pattern, wrapped);
  else if (method == "PUT") http_.Put(pattern, wrapped);
  else if (method == "DELETE") http_.Delete(pattern, wrapped);
  else throw std::logic_error("Router: unsupported method " + method);
}

void Router::finish(std::function<bool(const httplib::Request&, httplib::Response&)> static_get) {
  auto unmatched = [routes = routes_](const httplib::Request& req, httplib::Response& res) {
    std::string allowed;
    for (const Route& r : *routes)
      if (std::regex_match(req.path, r.pattern) && allowed.find(r.method) == std::string::npos)
        allowed += (allowed.empty() ? "" : ", ") + r.method;
    if (!allowed.empty()) {
      res.set_header("Allow", allowed);
      send_error(res, 405, req.method + " is not allowed on " + req.path + " (allowed: " +
                               allowed + ")");
    } else {
      send_error(res, 404, "not found: " + req.path);
    }
  };
  http_.Get(".*", [static_get, unmatched](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, [&](const httplib::Request& r, httplib::Response& s) {
      if (!static_get(r, s)) unmatched(r, s);
    });
  });
  using Register = httplib::Server& (httplib::Server::*)(const std::string&,
                                                        httplib::Server::Handler);
  for (Register reg : std::initializer_list<Register>{
           &httplib::Server::Post, &httplib::Server::Put, &httplib::Server::Delete,
           &httplib::Server::Patch})
    (http_.*reg)(".*", [unmatched](const httplib::Request& req, httplib::Response& res) {
      guarded(req, res, unmatched);
    });
}

}  // namespace partsynth::server
