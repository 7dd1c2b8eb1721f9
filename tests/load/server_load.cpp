// Load and soak of `partsynth serve` on loopback (docs/BENCHMARKS.md "Server load and slow
// clients"): a sample collection is made, imported and analyzed with the built binary, which
// then serves it; N clients — each from its own loopback address, as N users would be — drive
// slider steps through sessions (docs/API.md "Sessions"), mesh reads, shape uploads and deletes,
// and analyze jobs (half of them cancelled) for a fixed time, while in the last two thirds a set
// of slowloris connections trickles header bytes. Reports answers per second, p50 / p99 latency,
// errors, the latency of a probe client before and during the slow pass, and the server's RSS
// before and after. Exit 0 only when there was no error, the probe was never delayed beyond
// --bound-ms during the slow pass, and the server stopped cleanly.
//
//   server_load --binary build/apps/partsynth/partsynth [--seconds 30] [--clients 50]
//               [--slow 12] [--shapes 60] [--bound-ms 1000] [--scratch DIR]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "raw_http.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using partsynth::testing::RawConnection;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Settings {
  fs::path binary;
  double seconds = 30;
  int clients = 50;
  int slow = 12;
  int shapes = 60;
  double bound_ms = 1000;
  fs::path scratch = fs::temp_directory_path() / "partsynth-server-load";
};

/// Run the CLI; false (with its command line on stderr) when it fails.
bool run(const Settings& s, const std::vector<std::string>& args) {
  std::string cmd = "'" + s.binary.string() + "' --quiet";
  for (const auto& a : args) cmd += " '" + a + "'";
  if (std::system(cmd.c_str()) == 0) return true;
  std::fprintf(stderr, "failed: %s\n", cmd.c_str());
  return false;
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

std::string random_token() {
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  std::string t;
  for (int i = 0; i < 16; ++i) {
    char b[3];
    std::snprintf(b, sizeof b, "%02x", static_cast<unsigned>(urandom.get()) & 0xff);
    t += b;
  }
  return t;
}

/// One request's outcome.
struct Sample {
  double ms;
  double at;  ///< seconds since the start
  bool error;
};

/// What every client records (merged at the end).
struct Record {
  std::vector<Sample> samples;
  std::vector<std::string> errors;
  long refused_busy = 0;  ///< 409 "a job is running" for an upload, delete or job: expected
  long jobs = 0, cancelled = 0, uploads = 0;
};

class Client {
 public:
  Client(int port, std::string source, std::string token, Clock::time_point start, Record& rec)
      : port_(port),
        source_(std::move(source)),
        auth_("Authorization: Bearer " + token + "\r\n"),
        start_(start),
        rec_(rec) {}

  /// Send a request (reconnecting when needed) and record it; `ok` lists the statuses that are
  /// not errors. The answer (status 0: none).
  RawConnection::Answer call(const std::string& method, const std::string& target,
                             const std::string& body, const std::string& type,
                             std::initializer_list<int> ok) {
    if (!conn_.connected() && !conn_.connect(port_, source_)) {
      note_error(method + " " + target + ": cannot connect");
      return {};
    }
    const auto t = Clock::now();
    auto a =
        conn_.request(method, target, port_,
                      auth_ + (type.empty() ? "" : "Content-Type: " + type + "\r\n"), body, 10s);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    const bool good = std::find(ok.begin(), ok.end(), a.status) != ok.end();
    rec_.samples.push_back({ms, std::chrono::duration<double>(t - start_).count(), !good});
    if (a.status == 409) ++rec_.refused_busy;
    if (!good)
      note_error(method + " " + target + ": " +
                 (a.status ? std::to_string(a.status) + " " + a.body.substr(0, 160)
                           : std::string("no answer within 10 s")));
    if (a.status == 0) conn_.close();
    return a;
  }
  json call_json(const std::string& method, const std::string& target, const json& body,
                 std::initializer_list<int> ok) {
    const auto a = call(method, target, body.is_null() ? "" : body.dump(),
                        body.is_null() ? "" : "application/json", ok);
    try {
      return a.body.empty() ? json() : json::parse(a.body);
    } catch (const json::parse_error&) {
      note_error(method + " " + target + ": not JSON");
      return json();
    }
  }

 private:
  void note_error(const std::string& e) {
    if (rec_.errors.size() < 20) rec_.errors.push_back(e);
  }
  int port_;
  std::string source_, auth_;
  Clock::time_point start_;
  Record& rec_;
  RawConnection conn_;
};

/// The collection facts the clients need.
struct Collection {
  std::vector<std::string> chairs;  ///< shapes with legs and seat (select_edge legs:seat)
  int parameters = 0;               ///< of the seat-legs relation
  std::vector<std::pair<double, double>> ranges;
  int shapes = 0;
};

void explorer(Client& c, const Collection& col, const std::atomic<bool>& stop, unsigned seed) {
  std::mt19937 rng(seed);
  std::string id;
  for (long step = 0; !stop; ++step) {
    if (id.empty() || step % 400 == 0) {
      id = c.call_json("POST", "/api/sessions", nullptr, {201}).value("session", "");
      if (id.empty()) continue;
      const std::string shape = col.chairs[rng() % col.chairs.size()];
      c.call_json("POST", "/api/sessions/" + id + "/steps",
                  {{"steps",
                    {{{"op", "select_shape"}, {"shape", shape}},
                     {{"op", "select_edge"}, {"edge", "legs:seat"}}}}},
                  {200});
    }
    const unsigned r = rng() % 100;
    if (r < 85) {  // a slider move and the best fits, as the page sends it
      json values = json::array();
      for (const auto& [lo, hi] : col.ranges)
        values.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
      c.call_json("POST", "/api/sessions/" + id + "/steps",
                  {{"steps",
                    {{{"op", "set_parameters"}, {"values", values}},
                     {{"op", "best_fit"}, {"all_relations", false}, {"k", 5}}}}},
                  {200});
    } else if (r < 92) {
      c.call("GET", "/api/sessions/" + id + "/mesh", "", "", {200});
    } else if (r < 99) {
      c.call("GET", "/api/shapes/" + std::to_string(rng() % col.shapes) + "/mesh", "", "", {200});
    } else {
      c.call("GET", "/api/sessions/" + id, "", "", {200});
    }
  }
}

/// Uploads a small OFF shape and deletes it again, over and over (409 while a job runs).
void uploader(Client& c, Record& rec, const std::atomic<bool>& stop) {
  const std::string off =
      "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
      "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  for (long k = 0; !stop; ++k) {
    const auto up = c.call("POST", "/api/shapes?name=load_" + std::to_string(k) + "&format=off",
                           off, "application/octet-stream", {201, 409});
    if (up.status != 201) {
      std::this_thread::sleep_for(50ms);
      continue;
    }
    ++rec.uploads;
    const int index = json::parse(up.body)["index"];
    while (!stop) {
      const auto del = c.call("DELETE", "/api/shapes/" + std::to_string(index), "", "", {200, 409});
      if (del.status != 409) break;
      std::this_thread::sleep_for(50ms);
    }
  }
}

/// Analyze jobs one after another; every second one is cancelled after 200 ms.
void job_driver(Client& c, Record& rec, const std::atomic<bool>& stop) {
  for (long k = 0; !stop; ++k) {
    const json start = c.call_json("POST", "/api/jobs", {{"kind", "analyze"}}, {202, 409});
    const std::string id = start.value("job", "");
    if (id.empty()) {
      std::this_thread::sleep_for(100ms);
      continue;
    }
    ++rec.jobs;
    const auto t = Clock::now();
    bool asked = false;
    for (;;) {
      std::this_thread::sleep_for(50ms);
      if (k % 2 && !asked && Clock::now() - t > 200ms) {
        c.call("DELETE", "/api/jobs/" + id, "", "", {200});
        asked = true;
      }
      const json s = c.call_json("GET", "/api/jobs/" + id, nullptr, {200});
      const std::string state = s.value("state", "");
      if (state == "running") continue;
      if (state == "cancelled")
        ++rec.cancelled;
      else if (state != "done")
        rec.errors.push_back("job " + id + " ended " + s.dump());
      break;
    }
    std::this_thread::sleep_for(300ms);
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--binary")
      s.binary = v;
    else if (k == "--seconds")
      s.seconds = std::atof(v.c_str());
    else if (k == "--clients")
      s.clients = std::atoi(v.c_str());
    else if (k == "--slow")
      s.slow = std::atoi(v.c_str());
    else if (k == "--shapes")
      s.shapes = std::atoi(v.c_str());
    else if (k == "--bound-ms")
      s.bound_ms = std::atof(v.c_str());
    else if (k == "--scratch")
      s.scratch = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (s.binary.empty() || !fs::exists(s.binary) || s.clients < 3 || s.clients > 200) {
    std::fprintf(stderr,
                 "usage: server_load --binary PARTSYNTH [--seconds S] [--clients 3..200] "
                 "[--slow K] [--shapes N] [--bound-ms B] [--scratch DIR]\n");
    return 2;
  }
  fs::remove_all(s.scratch);
  fs::create_directories(s.scratch);
  const fs::path db = s.scratch / "chairs.psdb";
  const auto t_setup = Clock::now();
  if (!run(s, {"sample", "--family", "chairs", "--count", std::to_string(s.shapes), "--seed", "1",
               "-o", (s.scratch / "chairs").string()}) ||
      !run(s, {"import", (s.scratch / "chairs").string(), "-o", db.string()}) ||
      !run(s, {"analyze", db.string()}))
    return 1;
  std::printf("collection: %d sample chairs, made and analyzed in %.1f s\n", s.shapes,
              std::chrono::duration<double>(Clock::now() - t_setup).count());

  // The server, with its token from the environment (not on the command line).
  const std::string token = random_token();
  int out[2];
  if (pipe(out) != 0) return 1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    setenv("PARTSYNTH_TOKEN", token.c_str(), 1);
    execl(s.binary.c_str(), s.binary.c_str(), "--quiet", "serve", db.c_str(), "--port", "0",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  FILE* server_out = fdopen(out[0], "r");
  char line[512] = {0};
  int port = 0;
  if (!std::fgets(line, sizeof line, server_out) ||
      std::sscanf(line, "serving http://127.0.0.1:%d/", &port) != 1) {
    std::fprintf(stderr, "the server printed no URL: %s\n", line);
    kill(pid, SIGKILL);
    return 1;
  }
  const long rss_before = rss_kib(pid);

  // The collection as the clients see it.
  Record setup;
  const auto start = Clock::now();
  Client first(port, "127.0.0.7", token, start, setup);
  const json coll = first.call_json("GET", "/api/collection", nullptr, {200});
  Collection col;
  const json labels = coll.value("labels", json::array());
  int legs = -1, seat = -1;
  for (const auto& l : labels) {
    if (l["name"] == "legs") legs = l["index"];
    if (l["name"] == "seat") seat = l["index"];
  }
  for (const auto& sh : coll.value("shapes", json::array())) {
    const auto& ls = sh["labels"];
    if (std::find(ls.begin(), ls.end(), legs) != ls.end() &&
        std::find(ls.begin(), ls.end(), seat) != ls.end())
      col.chairs.push_back(sh["name"]);
  }
  col.shapes = static_cast<int>(coll.value("shapes", json::array()).size());
  for (const auto& r : coll.value("relations", json::array()))
    if (r["name"] == "seat-legs" || r["name"] == "legs-seat") {
      col.parameters = r["parameters"];
      for (const auto& range : r["score_range"]) col.ranges.emplace_back(range[0], range[1]);
    }
  if (col.chairs.empty() || col.ranges.empty()) {
    std::fprintf(stderr, "the collection has no seat-legs relation: %s\n",
                 coll.dump().substr(0, 300).c_str());
    kill(pid, SIGKILL);
    return 1;
  }

  // The clients, the probe and the slow pass.
  std::atomic<bool> stop{false};
  std::vector<Record> records(static_cast<size_t>(s.clients));
  std::vector<std::thread> threads;
  for (int i = 0; i < s.clients; ++i)
    threads.emplace_back([&, i] {
      Client c(port, "127.0.0." + std::to_string(10 + i), token, start, records[i]);
      if (i == 0)
        uploader(c, records[i], stop);
      else if (i == 1)
        job_driver(c, records[i], stop);
      else
        explorer(c, col, stop, static_cast<unsigned>(i));
    });
  Record probe_rec;
  threads.emplace_back([&] {
    Client probe(port, "127.0.0.9", token, start, probe_rec);
    const std::string id =
        probe.call_json("POST", "/api/sessions", nullptr, {201}).value("session", "");
    while (!stop) {
      probe.call("GET", "/api/sessions/" + id, "", "", {200});
      std::this_thread::sleep_for(50ms);
    }
  });
  // The slow pass runs through the last two thirds (longer than the 10 s header deadline of a
  // 30 s run, so the server's cuts show); the first third is the comparison without it.
  const double slow_from = s.seconds / 3, slow_to = s.seconds + 1;
  std::atomic<long> slow_cut{0};
  threads.emplace_back([&] {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(slow_from));
    std::vector<RawConnection> slow(static_cast<size_t>(s.slow));
    const std::string head =
        "GET /api/collection HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n";
    const auto until = start + std::chrono::duration<double>(slow_to);
    for (size_t tick = 0; Clock::now() < until && !stop; ++tick) {
      for (auto& c : slow) {
        if (!c.connected() || !c.send(tick % 2 ? "X" : "-")) {
          if (c.connected()) ++slow_cut;
          c.connect(port, "127.0.0.8") && c.send(head);
        }
      }
      std::this_thread::sleep_for(500ms);
    }
  });
  std::this_thread::sleep_until(start + std::chrono::duration<double>(s.seconds));
  stop = true;
  for (auto& t : threads) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const long rss_after = rss_kib(pid);

  // Stop the server: SIGTERM must end it with exit 0.
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const bool clean_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::fclose(server_out);

  std::vector<double> all, during, outside, probe_before, probe_during;
  long errors = 0, refused = 0, jobs = 0, cancelled = 0, uploads = 0;
  std::vector<std::string> messages;
  for (Record* r : [&] {
         std::vector<Record*> v{&setup, &probe_rec};
         for (auto& x : records) v.push_back(&x);
         return v;
       }()) {
    for (const Sample& x : r->samples) {
      errors += x.error;
      if (r == &probe_rec) {
        (x.at >= slow_from && x.at < slow_to ? probe_during : probe_before).push_back(x.ms);
        continue;
      }
      all.push_back(x.ms);
      (x.at >= slow_from && x.at < slow_to ? during : outside).push_back(x.ms);
    }
    refused += r->refused_busy;
    jobs += r->jobs;
    cancelled += r->cancelled;
    uploads += r->uploads;
    messages.insert(messages.end(), r->errors.begin(), r->errors.end());
  }
  const double probe_max =
      probe_during.empty() ? 0 : *std::max_element(probe_during.begin(), probe_during.end());
  std::printf("%d clients for %.1f s (+1 probe; %d slow connections from %.1f s on)\n", s.clients,
              wall, s.slow, slow_from);
  std::printf("answers: %zu (%.0f /s), p50 %.2f ms, p99 %.2f ms, max %.1f ms\n", all.size(),
              static_cast<double>(all.size()) / wall, percentile(all, 0.5), percentile(all, 0.99),
              all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()));
  std::printf(
      "  before the slow pass: p50 %.2f ms, p99 %.2f ms; during it: p50 %.2f ms, p99 "
      "%.2f ms\n",
      percentile(outside, 0.5), percentile(outside, 0.99), percentile(during, 0.5),
      percentile(during, 0.99));
  std::printf(
      "probe: p99 %.2f ms before, p99 %.2f ms and max %.1f ms during the slow pass "
      "(bound %.0f ms)\n",
      percentile(probe_before, 0.99), percentile(probe_during, 0.99), probe_max, s.bound_ms);
  std::printf("slow connections cut by the server: %ld\n", slow_cut.load());
  std::printf("uploads %ld, jobs %ld (%ld cancelled), 409 while a job ran: %ld\n", uploads, jobs,
              cancelled, refused);
  std::printf("server RSS: %.1f MiB before, %.1f MiB after\n", rss_before / 1024.0,
              rss_after / 1024.0);
  std::printf("errors: %ld answers, %zu messages%s\n", errors, messages.size(),
              clean_exit ? "" : " (the server did not exit cleanly)");
  for (const auto& m : messages) std::printf("  %s\n", m.c_str());
  const bool ok = errors == 0 && messages.empty() && clean_exit && probe_max <= s.bound_ms &&
                  !probe_during.empty();
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  fs::remove_all(s.scratch);
  return ok ? 0 : 1;
}
