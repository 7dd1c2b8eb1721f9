#pragma once
/// The checks every request of `partsynth serve` passes before it is routed and before its
/// body is read (docs/API.md "Trust model"), in this order:
///   1. the client's request rate (429, ClientLimits);
///   2. Host: the bound host:port, localhost:port or 127.0.0.1:port ([::1]:port) — a page
///      on another site whose name was rebound to this address (DNS rebinding) is refused with
///      403; a server bound to every interface (0.0.0.0, ::) accepts any host with its port;
///   3. Origin, on every state-changing request (POST, PUT, PATCH, DELETE) that carries one:
///      only this server's own origin (403, a cross-site form or fetch);
///   4. the access token on every /api request: `Authorization: Bearer TOKEN` or
///      `X-Partsynth-Token: TOKEN`, compared in constant time (401); static files need none;
///   5. the body's Content-Type and declared length against its route (415, 413; Router).
/// A request refused while its body is still unread closes its connection after the answer.
#include <string>
#include <vector>

#include "server/client_limits.h"
#include "server/http.h"
#include "server/router.h"

namespace partsynth::server {

/// Refuse settings that would expose the API: a non-loopback `host` without an explicit
/// `token`, or a token that is not one (access_token_problem). @throws UsageError.
void check_trust_settings(const std::string& host, const std::string& token);

class RequestGuard {
 public:
  /// `host`: the address the server binds; `token`: the access token; `clients` and
  /// `body_check` must outlive the guard's use.
  RequestGuard(std::string host, std::string token, ClientLimits& clients,
               Router::BodyCheck body_check);

  /// Set once the port is known (after bind): the Host values accepted follow from it.
  void set_port(int port);

  /// The pre-routing handler: Handled with a JSON error when the request is refused.
  httplib::Server::HandlerResponse operator()(const httplib::Request& req,
                                              httplib::Response& res) const {
    return check(req, res, /*count=*/true);
  }

  /// The Expect: 100-continue handler (curl sends it before a large body): the same checks
  /// (not counted against the rate; the request is counted when it is routed), so a refused
  /// upload is answered before its body is sent. Returns 100 or the refusal's status.
  int expect_continue(const httplib::Request& req, httplib::Response& res) const {
    return check(req, res, /*count=*/false) == httplib::Server::HandlerResponse::Handled
               ? res.status
               : 100;
  }

 private:
  httplib::Server::HandlerResponse check(const httplib::Request& req, httplib::Response& res,
                                         bool count) const;
  bool host_allowed(const std::string& host_header) const;

  std::string host_;
  std::string token_;
  ClientLimits& clients_;
  Router::BodyCheck body_check_;
  int port_ = -1;
  bool any_host_ = false;
  std::vector<std::string> hosts_;  ///< accepted Host values, lowercase
};

}  // namespace partsynth::server
