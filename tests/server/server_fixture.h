#pragma once
// A `partsynth serve` server in-process on a free port over a small sample collection made as a
// user makes one (`partsynth sample --family chairs --count 30 --seed 1`, `import`, `analyze`),
// and an httplib client for it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "server/http.h"

#include "partsynth/cli.h"
#include "server/server.h"
#include "test_data.h"

namespace partsynth::testing {

/// The folder of this test process's sample collections (ctest runs tests in parallel processes).
inline std::filesystem::path server_data_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::path(PARTSYNTH_BINARY_DIR) / "test-scratch" /
                   ("server-db-" + std::to_string(getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// The sample folder (30 chairs, seed 1), written once per process.
inline std::filesystem::path sample_folder() {
  static const std::filesystem::path dir = [] {
    const auto d = server_data_dir() / "chairs";
    const int rc = cli::run({"--quiet", "sample", "--family", "chairs", "--count", "30", "--seed",
                             "1", "-o", d.string()});
    EXPECT_EQ(rc, 0);
    return d;
  }();
  return dir;
}

/// An imported database of the sample folder; analyzed when `analyzed`. Made once per process.
inline std::filesystem::path sample_db(bool analyzed) {
  static const std::filesystem::path imported = [] {
    const auto f = server_data_dir() / "imported.psdb";
    EXPECT_EQ(cli::run({"--quiet", "import", sample_folder().string(), "-o", f.string()}), 0);
    return f;
  }();
  static const std::filesystem::path done = [] {
    const auto f = server_data_dir() / "analyzed.psdb";
    std::filesystem::copy_file(imported, f);
    EXPECT_EQ(cli::run({"--quiet", "analyze", f.string()}), 0);
    return f;
  }();
  return analyzed ? done : imported;
}

/// A private copy of a sample database for a test that changes it.
inline std::filesystem::path db_copy(bool analyzed) {
  const auto dir = scratch_dir();
  const auto f = dir / "copy.psdb";
  std::filesystem::copy_file(sample_db(analyzed), f);
  return f;
}

/// A server on 127.0.0.1 and a free port, answering on its own thread until destroyed; its
/// client() sends the server's access token with every request (docs/API.md "Trust model").
class TestServer {
 public:
  /// `configure` may change the options (limits, timeouts) before the server starts.
  explicit TestServer(const std::filesystem::path& db,
                      const std::function<void(server::ServerOptions&)>& configure = {}) {
    server::ServerOptions o;
    o.db = db;
    o.port = 0;
    o.web_dir = std::filesystem::path(PARTSYNTH_SOURCE_DIR) / "web";
    o.node_modules_dir = std::filesystem::path(PARTSYNTH_SOURCE_DIR) / "node_modules";
    if (configure) configure(o);
    server_ = std::make_unique<server::ViewerServer>(o);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->listen(); });
    while (!server_->running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    client_ = new_client();
  }
  /// Another client of the server, with the token (each has its own connection).
  std::unique_ptr<httplib::Client> new_client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_read_timeout(120, 0);
    c->set_bearer_token_auth(server_->token());
    return c;
  }
  ~TestServer() {
    server_->stop();
    thread_.join();
  }
  httplib::Client& client() { return *client_; }
  server::ViewerServer& server() { return *server_; }
  int port() const { return port_; }
  const std::string& token() const { return server_->token(); }

 private:
  std::unique_ptr<server::ViewerServer> server_;
  int port_ = 0;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

/// The JSON body of a response (fails the test when there is no response or no JSON).
inline nlohmann::json body_json(const httplib::Result& r) {
  EXPECT_TRUE(r) << "no response: " << httplib::to_string(r.error());
  if (!r) return nullptr;
  try {
    return nlohmann::json::parse(r->body);
  } catch (const nlohmann::json::parse_error&) {
    ADD_FAILURE() << "not JSON (status " << r->status << "): " << r->body.substr(0, 200);
    return nullptr;
  }
}

/// POST a JSON body.
inline httplib::Result post_json(httplib::Client& c, const std::string& path,
                                 const nlohmann::json& body) {
  return c.Post(path.c_str(), body.dump(), "application/json");
}

/// A decoded PSM1 mesh (docs/API.md "Binary mesh"), read independently of the server's encoder.
struct Psm1 {
  uint32_t nv = 0, nf = 0;
  std::vector<float> positions;
  std::vector<uint32_t> triangles;
  std::vector<int32_t> labels, parts;
};

inline Psm1 decode_psm1(const std::string& b) {
  Psm1 m;
  EXPECT_GE(b.size(), 12u);
  if (b.size() < 12) return m;
  EXPECT_EQ(b.substr(0, 4), "PSM1");
  std::memcpy(&m.nv, b.data() + 4, 4);
  std::memcpy(&m.nf, b.data() + 8, 4);
  const size_t expected = 12 + 12 * size_t{m.nv} + 12 * size_t{m.nf} + 8 * size_t{m.nf};
  EXPECT_EQ(b.size(), expected);
  if (b.size() != expected) return m;
  size_t at = 12;
  auto read = [&](auto& v, size_t n) {
    v.resize(n);
    std::memcpy(v.data(), b.data() + at, 4 * n);
    at += 4 * n;
  };
  read(m.positions, 3 * size_t{m.nv});
  read(m.triangles, 3 * size_t{m.nf});
  read(m.labels, m.nf);
  read(m.parts, m.nf);
  return m;
}

}  // namespace partsynth::testing

/// What every server test uses.
namespace partsynth::server_test {
using nlohmann::json;
using testing::body_json;
using testing::post_json;
using testing::TestServer;
}  // namespace partsynth::server_test
