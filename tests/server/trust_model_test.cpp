// The server's trust model (docs/API.md "Trust model"): an access token on every /api request,
// the Host and Origin checks, JSON bodies only as application/json, uploads only as
// application/octet-stream, and no non-loopback server without an explicit token.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "partsynth/core/error.h"
#include "raw_http.h"
#include "run_cli.h"
#include "server/access_token.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

/// A client of `srv` that sends no token.
std::unique_ptr<httplib::Client> bare_client(const TestServer& srv) {
  auto c = std::make_unique<httplib::Client>("127.0.0.1", srv.port());
  c->set_read_timeout(60, 0);
  return c;
}

/// `partsynth --quiet serve DB ARGS`, stopped by `timeout` after 20 s: a server that did start
/// (the refusal missing) fails the test instead of keeping it waiting.
testing::CliResult bounded_serve(const std::filesystem::path& db, const std::string& args,
                                 const std::filesystem::path& dir) {
  const std::string cmd = "timeout 20 " + testing::q(testing::cli_binary()) + " --quiet serve " +
                          testing::q(db) + " " + args + " </dev/null 2>" + testing::q(dir / "err");
  testing::CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream err;
  err << std::ifstream(dir / "err").rdbuf();
  r.err = err.str();
  return r;
}

int trust_status(const httplib::Result& r) {
  EXPECT_TRUE(r) << httplib::to_string(r.error());
  if (!r) return -1;
  const json j = body_json(r);
  EXPECT_EQ(j["status"], r->status) << r->body;
  return r->status;
}

TEST(TrustModel, EveryApiRequestNeedsTheToken) {
  TestServer srv(testing::sample_db(true));
  EXPECT_EQ(srv.token().size(), 32u);
  EXPECT_TRUE(std::regex_match(srv.token(), std::regex("[0-9a-f]{32}")));
  EXPECT_NE(srv.server().url().find("/?token=" + srv.token()), std::string::npos)
      << srv.server().url();
  const auto bare = bare_client(srv);
  auto& c = *bare;
  const auto none = c.Get("/api/collection");
  EXPECT_EQ(trust_status(none), 401);
  EXPECT_NE(none->get_header_value("WWW-Authenticate").find("Bearer"), std::string::npos);
  EXPECT_NE(body_json(none)["error"].get<std::string>().find("token"), std::string::npos);
  // Every API route, every method, and unknown API paths too (nothing leaks what exists).
  EXPECT_EQ(trust_status(c.Post("/api/sessions")), 401);
  EXPECT_EQ(trust_status(c.Delete("/api/shapes/0")), 401);
  EXPECT_EQ(trust_status(c.Get("/api/nothing")), 401);
  EXPECT_EQ(trust_status(c.Get("/api/shapes/0/mesh")), 401);
  // A wrong token of the right length, a prefix, and the right one in a query: refused.
  std::string wrong = srv.token();
  wrong[5] = wrong[5] == 'a' ? 'b' : 'a';
  EXPECT_EQ(trust_status(c.Get("/api/collection", {{"X-Partsynth-Token", wrong}})), 401);
  EXPECT_EQ(
      trust_status(c.Get("/api/collection", {{"X-Partsynth-Token", srv.token().substr(0, 31)}})),
      401);
  EXPECT_EQ(trust_status(c.Get(("/api/collection?token=" + srv.token()).c_str())), 401);
  // Both header forms work.
  EXPECT_EQ(c.Get("/api/collection", {{"X-Partsynth-Token", srv.token()}})->status, 200);
  EXPECT_EQ(c.Get("/api/collection", {{"Authorization", "Bearer " + srv.token()}})->status, 200);
  // Nothing was created by the refused POST: the database is the sample's.
  EXPECT_EQ(body_json(srv.client().Get("/api/collection"))["shapes"].size(), 30u);
  // The page and its scripts are served without a token (it arrives with the page's URL).
  EXPECT_EQ(c.Get("/")->status, 200);
  EXPECT_EQ(c.Get("/js/boot.js")->status, 200);
  EXPECT_EQ(c.Get("/node_modules/three/build/three.module.js")->status, 200);
}

TEST(TrustModel, TokensAreRandomAndComparedExactly) {
  const std::string a = server::generate_access_token(), b = server::generate_access_token();
  EXPECT_EQ(a.size(), 2u * server::k_token_bytes);
  EXPECT_NE(a, b);
  EXPECT_TRUE(server::tokens_equal(a, a));
  EXPECT_FALSE(server::tokens_equal(a, b));
  EXPECT_FALSE(server::tokens_equal(a.substr(0, 31), a));
  EXPECT_FALSE(server::tokens_equal(a + "0", a));
  EXPECT_FALSE(server::tokens_equal("", a));
  EXPECT_EQ(server::access_token_problem(a), "");
  EXPECT_NE(server::access_token_problem("short"), "");
  EXPECT_NE(server::access_token_problem("has spaces in the token"), "");
  EXPECT_NE(server::access_token_problem("quote\"in-the-token-xyz"), "");
  for (const char* h : {"127.0.0.1", "127.1.2.3", "::1", "[::1]", "localhost", "::ffff:127.0.0.1"})
    EXPECT_TRUE(server::is_loopback_host(h)) << h;
  for (const char* h : {"0.0.0.0", "::", "192.168.1.10", "10.0.0.1", "example.com", "128.0.0.1",
                        "localhost.example.com"})
    EXPECT_FALSE(server::is_loopback_host(h)) << h;
}

TEST(TrustModel, HostMustBeThisServer) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string port = std::to_string(srv.port());
  // DNS rebinding: a page of evil.example whose name now resolves to 127.0.0.1.
  const auto rebound = c.Get("/api/collection", {{"Host", "evil.example:" + port}});
  EXPECT_EQ(trust_status(rebound), 403);
  EXPECT_NE(body_json(rebound)["error"].get<std::string>().find("evil.example"), std::string::npos);
  EXPECT_EQ(trust_status(c.Get("/", {{"Host", "evil.example:" + port}})), 403);
  EXPECT_EQ(trust_status(c.Get("/api/collection", {{"Host", "127.0.0.1:1"}})), 403);
  EXPECT_EQ(trust_status(c.Post("/api/sessions", {{"Host", "evil.example"}}, "", "")), 403);
  for (const std::string& host : {"127.0.0.1:" + port, "localhost:" + port, "LocalHost:" + port})
    EXPECT_EQ(c.Get("/api/collection", {{"Host", host}})->status, 200) << host;
}

TEST(TrustModel, CrossOriginWritesAreRefused) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string self = "http://127.0.0.1:" + std::to_string(srv.port());
  // A form or fetch from another site: refused before anything runs.
  const auto foreign = c.Post("/api/sessions", {{"Origin", "http://evil.example"}}, "", "");
  EXPECT_EQ(trust_status(foreign), 403);
  EXPECT_NE(body_json(foreign)["error"].get<std::string>().find("cross-origin"), std::string::npos);
  EXPECT_EQ(trust_status(c.Post("/api/sessions", {{"Origin", "null"}}, "", "")), 403);
  EXPECT_EQ(trust_status(c.Delete("/api/shapes/0", {{"Origin", "http://evil.example"}})), 403);
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(trust_status(c.Post("/api/shapes?name=foreign&format=off",
                                {{"Origin", "http://localhost.evil.example"}}, off,
                                "application/octet-stream")),
            403);
  EXPECT_EQ(trust_status(c.Post("/api/jobs", {{"Origin", self + ".evil.example"}},
                                R"({"kind": "analyze"})", "application/json")),
            403);
  EXPECT_FALSE(srv.server().state().jobs.running());
  EXPECT_EQ(body_json(c.Get("/api/collection"))["shapes"].size(), 30u) << "nothing was changed";
  // The page's own origin, and requests without Origin (curl, the tests' clients), pass.
  EXPECT_EQ(c.Post("/api/sessions", {{"Origin", self}}, "", "")->status, 201);
  EXPECT_EQ(c.Post("/api/sessions")->status, 201);
  // Reads carry no state change; the browser keeps their answers from other sites (no CORS).
  const auto read = c.Get("/api/collection", {{"Origin", "http://evil.example"}});
  EXPECT_EQ(read->status, 200);
  EXPECT_FALSE(read->has_header("Access-Control-Allow-Origin"));
}

TEST(TrustModel, BodiesMustHaveTheirContentType) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = body_json(c.Post("/api/sessions"))["session"];
  const std::string steps = "/api/sessions/" + id + "/steps";
  const std::string step = R"({"op": "select_shape", "shape": "chairs_0001"})";
  // text/plain is what a cross-site form or "simple" fetch may send without a preflight.
  const auto plain = c.Post(steps.c_str(), step, "text/plain");
  EXPECT_EQ(trust_status(plain), 415);
  EXPECT_NE(body_json(plain)["error"].get<std::string>().find("application/json"),
            std::string::npos);
  EXPECT_EQ(trust_status(c.Post(steps.c_str(), step, "application/x-www-form-urlencoded")), 415);
  EXPECT_EQ(trust_status(c.Post(steps.c_str(), step, "multipart/form-data; boundary=x")), 415);
  EXPECT_EQ(trust_status(c.Post("/api/labels", R"({"name": "x"})", "")), 415);
  EXPECT_EQ(trust_status(c.Put("/api/shapes/0/labels", R"({"labels": []})", "text/plain")), 415);
  EXPECT_EQ(body_json(c.Get(("/api/sessions/" + id).c_str()))["has_shape"], false)
      << "the refused step did not run";
  // application/json with parameters is JSON.
  EXPECT_EQ(c.Post(steps.c_str(), step, "application/json; charset=utf-8")->status, 200);
  EXPECT_EQ(c.Post(steps.c_str(), step, "Application/JSON")->status, 200);
}

TEST(TrustModel, FormEncodedUploadIs415Not413) {
  TestServer srv(testing::db_copy(false));
  auto& c = srv.client();
  // A real OFF file larger than httplib's 8 KiB form limit, sent as curl --data does.
  std::string off = "OFF\n900 300 0\n";
  for (int v = 0; v < 900; ++v)
    off += std::to_string(v % 7) + ".25 " + std::to_string(v % 5) + ".5 " + std::to_string(v) +
           ".125\n";
  for (int f = 0; f < 300; ++f)
    off += "3 " + std::to_string(3 * f) + " " + std::to_string(3 * f + 1) + " " +
           std::to_string(3 * f + 2) + "\n";
  ASSERT_GT(off.size(), 8192u);
  for (const char* type : {"application/x-www-form-urlencoded", "text/plain", ""}) {
    const auto r = c.Post("/api/shapes?name=formed&format=off", off, type);
    EXPECT_EQ(trust_status(r), 415) << type;
    const std::string msg = body_json(r)["error"];
    EXPECT_NE(msg.find("application/octet-stream"), std::string::npos) << msg;
  }
  EXPECT_EQ(body_json(c.Get("/api/collection"))["shapes"].size(), 30u) << "nothing was added";
  // The same bytes as application/octet-stream are a shape; over the limit is still 413.
  EXPECT_EQ(c.Post("/api/shapes?name=formed&format=off", off, "application/octet-stream")->status,
            201);
  // A declared length over the limit is refused before the body is sent (no 64 MiB read).
  testing::RawConnection raw;
  ASSERT_TRUE(raw.connect(srv.port()));
  ASSERT_TRUE(raw.send("POST /api/shapes?name=huge&format=off HTTP/1.1\r\nHost: 127.0.0.1:" +
                       std::to_string(srv.port()) + "\r\nAuthorization: Bearer " + srv.token() +
                       "\r\nContent-Type: application/octet-stream\r\nContent-Length: " +
                       std::to_string((size_t{64} << 20) + 1) + "\r\n\r\n"));
  const auto big = raw.read_answer(std::chrono::seconds(10));
  EXPECT_EQ(big.status, 413) << big.body;
  EXPECT_NE(big.body.find("at most"), std::string::npos) << big.body;
}

TEST(TrustModel, NonLoopbackNeedsAnExplicitToken) {
  // In-process: the server refuses to exist.
  server::ServerOptions o;
  o.db = testing::sample_db(true);
  o.host = "0.0.0.0";
  EXPECT_THROW(server::ViewerServer{o}, UsageError);
  o.token = "tooshort";
  EXPECT_THROW(server::ViewerServer{o}, UsageError);
  // The binary: exit 2 with a usage message, before it creates the missing database.
  if (!std::filesystem::exists(testing::cli_binary()))
    GTEST_SKIP() << "partsynth binary not built at " << testing::cli_binary();
  const auto dir = testing::scratch_dir();
  for (const std::string host : {"0.0.0.0", "192.0.2.1", "::"}) {
    const auto r = bounded_serve(dir / "new.psdb", "--host " + host + " --port 0", dir);
    EXPECT_EQ(r.exit_code, 2) << host << ": " << r.err;
    EXPECT_NE(r.err.find("--token"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("PARTSYNTH_TOKEN"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "no serving line";
    EXPECT_FALSE(std::filesystem::exists(dir / "new.psdb"));
  }
  const auto bad = bounded_serve(dir / "new.psdb", "--token 'not a token' --port 0", dir);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// The in-process path the request fuzzer drives (ViewerServer::answer_in_process) passes the same
// checks as a socket connection and answers keep-alive requests one after the other.
TEST(TrustModel, InProcessAnswersPassTheSameChecks) {
  server::ServerOptions o;
  o.db = testing::sample_db(true);
  o.port = 8080;  // not bound: the Host check uses it
  o.token = "in-process-token-0123456789";
  server::ViewerServer srv(o);
  const std::string host = "Host: 127.0.0.1:8080\r\n";
  const std::string auth = "Authorization: Bearer in-process-token-0123456789\r\n";
  const std::string get = "GET /api/collection HTTP/1.1\r\n";
  auto status_of = [](const std::string& answer) {
    return answer.rfind("HTTP/1.1 ", 0) == 0 ? std::atoi(answer.c_str() + 9) : -1;
  };
  EXPECT_EQ(status_of(srv.answer_in_process(get + host + "\r\n")), 401);
  EXPECT_EQ(status_of(srv.answer_in_process(get + "Host: evil.example:8080\r\n" + auth + "\r\n")),
            403);
  const std::string two = srv.answer_in_process(get + host + auth + "\r\n" + get + host + auth +
                                                "Connection: close\r\n\r\n");
  EXPECT_EQ(status_of(two), 200);
  const auto second = two.find("HTTP/1.1 ", 1);
  ASSERT_NE(second, std::string::npos) << "one answer for two requests";
  EXPECT_EQ(status_of(two.substr(second)), 200);
  EXPECT_NE(two.find("\"shapes\""), std::string::npos);
  // A JSON body as text/plain is refused before routing, as over a socket.
  const std::string post = "POST /api/sessions HTTP/1.1\r\n" + host + auth +
                           "Content-Type: text/plain\r\nContent-Length: 2\r\n\r\n{}";
  EXPECT_EQ(status_of(srv.answer_in_process(post)), 415);
}

}  // namespace
}  // namespace partsynth::server_test
