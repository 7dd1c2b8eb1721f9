// Tested by tests/server/trust_model_test.cpp (tokens, origins and hosts a request must have).
#include "server/request_guard.h"

#include <algorithm>
#include <cctype>

#include "partsynth/core/error.h"
#include "server/access_token.h"
#include "server/http_json.h"
#include "server/http_server.h"

namespace partsynth::server {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// ":PORT" (built by appending: GCC 12 warns falsely about `":" + std::to_string(port)`).
std::string port_suffix(int port) {
  std::string p(1, ':');
  p += std::to_string(port);
  return p;
}

/// "host" as it appears in a URL / Host header: IPv6 addresses in brackets.
std::string url_host(const std::string& host) {
  return host.find(':') != std::string::npos && host.front() != '[' ? "[" + host + "]" : host;
}

bool state_changing(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

bool has_unread_body(const httplib::Request& req) {
  const std::string length = req.get_header_value("Content-Length");
  return req.has_header("Transfer-Encoding") || (!length.empty() && length != "0");
}

/// The token a request carries ("" when none).
std::string request_token(const httplib::Request& req) {
  if (req.has_header("X-Partsynth-Token")) return req.get_header_value("X-Partsynth-Token");
  const std::string auth = req.get_header_value("Authorization");
  if (auth.size() > 7 && lower(auth.substr(0, 7)) == "bearer ") {
    const auto start = auth.find_first_not_of(' ', 7);
    return start == std::string::npos ? "" : auth.substr(start);
  }
  return "";
}

}  // namespace

void check_trust_settings(const std::string& host, const std::string& token) {
  if (!token.empty()) {
    const std::string problem = access_token_problem(token);
    if (!problem.empty()) throw UsageError("--token / PARTSYNTH_TOKEN: " + problem);
  }
  if (!is_loopback_host(host) && token.empty())
    throw UsageError("--host " + host +
                     " is reachable from the network: give the access token the API will require "
                     "with --token TOKEN or the environment variable PARTSYNTH_TOKEN (16 or more "
                     "characters of letters, digits, . _ ~ -), or serve on 127.0.0.1");
}

RequestGuard::RequestGuard(std::string host, std::string token, ClientLimits& clients,
                           Router::BodyCheck body_check)
    : host_(std::move(host)),
      token_(std::move(token)),
      clients_(clients),
      body_check_(std::move(body_check)),
      any_host_(is_wildcard_host(host_)) {}

void RequestGuard::set_port(int port) {
  port_ = port;
  hosts_.clear();
  const std::string p = port_suffix(port);
  for (const std::string& h : {url_host(host_), std::string("localhost"), std::string("127.0.0.1"),
                               std::string("[::1]")}) {
    hosts_.push_back(lower(h) + p);
    if (port == 80) hosts_.push_back(lower(h));
  }
}

bool RequestGuard::host_allowed(const std::string& host_header) const {
  const std::string h = lower(host_header);
  if (any_host_) {
    const std::string p = port_suffix(port_);
    return !h.empty() &&
           ((h.size() > p.size() && h.compare(h.size() - p.size(), p.size(), p) == 0) ||
            (port_ == 80 && h.find(':') == std::string::npos));
  }
  return std::find(hosts_.begin(), hosts_.end(), h) != hosts_.end();
}

httplib::Server::HandlerResponse RequestGuard::check(const httplib::Request& req,
                                                     httplib::Response& res, bool count) const {
  using Response = httplib::Server::HandlerResponse;
  auto refuse = [&](int status, const std::string& message) {
    send_error(res, status, message);
    if (has_unread_body(req)) {
      res.set_header("Connection", "close");
      if (ConnectionStream* c = HttpServer::current_connection()) c->close_after_response();
    }
    return Response::Handled;
  };
  if (count && !clients_.take_request(req.remote_addr)) {
    res.set_header("Retry-After", "1");
    return refuse(429,
                  "too many requests from this address (at most " +
                      std::to_string(static_cast<long>(clients_.options().requests_per_second)) +
                      " a second); slow down");
  }
  const std::string host = req.get_header_value("Host");
  if (!host_allowed(host))
    return refuse(403, "Host '" + host.substr(0, 100) + "' is not this server (" + url_host(host_) +
                           port_suffix(port_) + "): open the URL partsynth serve printed");
  if (state_changing(req.method) && req.has_header("Origin")) {
    const std::string origin = req.get_header_value("Origin");
    if (lower(origin) != "http://" + lower(host))
      return refuse(403, "cross-origin " + req.method + " refused (Origin '" +
                             origin.substr(0, 100) + "' is not http://" + host + ")");
  }
  if (req.path == "/api" || req.path.rfind("/api/", 0) == 0) {
    if (!tokens_equal(request_token(req), token_)) {
      res.set_header("WWW-Authenticate", "Bearer realm=\"partsynth\"");
      return refuse(401,
                    "missing or wrong access token: open the URL `partsynth serve` printed "
                    "(http://HOST:PORT/?token=...), or send the header "
                    "'Authorization: Bearer TOKEN'");
    }
  }
  try {
    body_check_(req);
  } catch (const HttpError& e) {
    return refuse(e.status(), e.what());
  }
  return Response::Unhandled;
}

}  // namespace partsynth::server
