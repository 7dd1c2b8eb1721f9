// libFuzzer target: the request path of `partsynth serve`, in-process and without a socket
// (ViewerServer::answer_in_process). The input is the raw bytes one client sends on one
// connection — request lines, headers, bodies, keep-alive requests one after the other — and
// goes through httplib's request parser, the pre-routing checks (rate, Host, Origin, access
// token, Content-Type and Content-Length: RequestGuard, Router::body_check), routing, path
// indices and query parameters, and every route's body parsing (JSON bodies within their depth
// limit, script steps, labels, co-analysis job options, uploaded meshes) and handler.
//
// The server works on a copy of a small analyzed sample (2 chairs of `partsynth sample --family
// chairs --count 2 --resolution 6 --seed 3`, the collection fuzz/make-seeds.sh takes its chair
// seeds from), with the access token k_token and Host 127.0.0.1:8080. Each input gets a fresh
// exploration session: the word SESSION in the input is replaced by its id, so inputs can run
// steps on a session. An input that changed the collection (upload, delete, labels, a job) is
// followed by a fresh server over a fresh copy, so every input starts from the same state.
// An answer of status 500 is a finding (an exception no handler expected): the target aborts.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_target.h"
#include "partsynth/cli.h"
#include "server/server.h"

namespace {

namespace fs = std::filesystem;
using partsynth::server::ServerOptions;
using partsynth::server::ViewerServer;

constexpr const char* k_token = "fuzz-access-token-0123456789";

/// One JSON request's bytes, as a client writes them.
std::string request(const std::string& method, const std::string& path, const std::string& body) {
  return method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nAuthorization: Bearer " +
         k_token +
         "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\n\r\n" + body;
}

/// The JSON body of a raw answer ("" when there is none).
nlohmann::json answer_body(const std::string& answer) {
  const auto start = answer.find("\r\n\r\n");
  if (start == std::string::npos) return {};
  return nlohmann::json::parse(answer.substr(start + 4), nullptr, /*allow_exceptions=*/false);
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_server_request: %s\n", what.c_str());
  std::abort();
}

/// Walk the answers httplib wrote one after the other (status line, headers, Content-Length
/// bytes of body); an answer 500 means an exception no handler expected: a finding.
void check_statuses(const std::string& answers) {
  size_t at = 0;
  // A HEAD answer has a Content-Length but no body: `at` can pass the end.
  while (at < answers.size() && answers.compare(at, 9, "HTTP/1.1 ") == 0) {
    const size_t head_end = answers.find("\r\n\r\n", at);
    if (head_end == std::string::npos) return;
    const std::string head = answers.substr(at, head_end - at);
    if (std::atoi(head.c_str() + 9) == 500) fail("an answer 500:\n" + answers.substr(at, 2000));
    size_t length = 0;
    const auto field = head.find("\r\nContent-Length: ");
    if (field != std::string::npos) length = std::strtoul(head.c_str() + field + 18, nullptr, 10);
    at = head_end + 4 + length;
  }
}

class FuzzServer {
 public:
  FuzzServer() {
    dir_ = fs::temp_directory_path() / ("partsynth-fuzz-server-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string sample = (dir_ / "chairs").string();
    pristine_ = dir_ / "pristine.psdb";
    if (partsynth::cli::run({"--quiet", "sample", "--family", "chairs", "--count", "2",
                             "--resolution", "6", "--seed", "3", "-o", sample}) != 0 ||
        partsynth::cli::run({"--quiet", "import", sample, "-o", pristine_.string()}) != 0 ||
        partsynth::cli::run({"--quiet", "analyze", pristine_.string()}) != 0)
      fail("cannot make the sample database in " + dir_.string());
    reset();
  }
  ~FuzzServer() {
    server_.reset();
    fs::remove_all(dir_);
  }

  /// A fresh server over a fresh copy of the sample database.
  void reset() {
    server_.reset();  // waits for a job that still runs
    const fs::path db = dir_ / "served.psdb";
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
    fs::copy_file(pristine_, db);
    ServerOptions o;
    o.db = db;
    o.port = 8080;  // only for the Host check: nothing is bound
    o.token = k_token;
    o.clients.requests_per_second = 1e12;  // every input comes from 127.0.0.1
    o.clients.burst = 1e12;
    o.web_dir = fs::path(PARTSYNTH_SOURCE_DIR) / "web";
    o.node_modules_dir = dir_ / "no-node-modules";
    o.upload_read_time = std::chrono::milliseconds(8000);  // within libFuzzer's -timeout
    server_ = std::make_unique<ViewerServer>(o);
    generation_ = server_->state().collection.generation();
  }

  void run(const std::string& input) {
    const nlohmann::json created =
        answer_body(server_->answer_in_process(request("POST", "/api/sessions", "{}")));
    if (!created.is_object() || !created.contains("session") || !created["session"].is_string())
      fail("POST /api/sessions did not answer a session id: " + created.dump());
    std::string bytes = input;
    const std::string id = created["session"].get<std::string>();
    for (auto at = bytes.find("SESSION"); at != std::string::npos;
         at = bytes.find("SESSION", at + id.size()))
      bytes.replace(at, 7, id);
    check_statuses(server_->answer_in_process(bytes));
    if (server_->state().jobs.running() ||
        server_->state().collection.generation() != generation_ || ++runs_ % 20000 == 0)
      reset();
  }

 private:
  fs::path dir_;
  fs::path pristine_;
  std::unique_ptr<ViewerServer> server_;
  long generation_ = 0;
  long runs_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static FuzzServer server;
  return partsynth::fuzz::run_one(
      [&] { server.run(std::string(partsynth::fuzz::as_text(data, size))); });
}
