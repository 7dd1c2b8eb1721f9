// Slow and greedy clients (docs/API.md "Trust model"): header-trickling connections are cut at
// the header deadline and never hold the worker pool; one client's connections and request
// rate are limited (429); a body that stalls is cut at its deadline; an upload's reader has a
// time budget.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "raw_http.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

TEST(SlowClients, TricklingHeadersDoNotBlockOtherRequests) {
  TestServer srv(testing::sample_db(true), [](server::ServerOptions& o) {
    o.timeouts.header = 3s;  // the default is 10 s; the same rule, a shorter test
  });
  const int port = srv.port();
  // 12 connections (more than httplib's default pool of 8 threads) that send a request line
  // and then one header byte every 200 ms, as a slowloris client does.
  constexpr int k_slow = 12;
  std::vector<std::unique_ptr<testing::RawConnection>> slow;
  for (int i = 0; i < k_slow; ++i) {
    slow.push_back(std::make_unique<testing::RawConnection>());
    ASSERT_TRUE(slow.back()->connect(port));
    ASSERT_TRUE(slow.back()->send(
        "GET /api/collection HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n"));
  }
  const auto start = Clock::now();
  std::atomic<bool> stop{false};
  std::vector<double> cut_at(k_slow, -1.0);
  std::thread trickle([&] {
    const std::string header = "X-Slow: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r\n";
    for (size_t at = 0; !stop; ++at) {
      for (int i = 0; i < k_slow; ++i)
        if (cut_at[i] < 0 && !slow[i]->send(header.substr(at % header.size(), 1)))
          cut_at[i] = ms_since(start);
      std::this_thread::sleep_for(200ms);
    }
  });
  // Meanwhile normal requests are answered at once, on new connections and a kept one.
  std::this_thread::sleep_for(500ms);
  auto fresh = srv.new_client();
  fresh->set_read_timeout(5, 0);
  for (int i = 0; i < 5; ++i) {
    const auto t = Clock::now();
    const auto r = (i % 2 ? *fresh : srv.client()).Get("/api/collection");
    ASSERT_TRUE(r) << "no answer while slow clients trickle: " << httplib::to_string(r.error());
    EXPECT_EQ(r->status, 200);
    EXPECT_LT(ms_since(t), 1000.0) << "a normal request waited for the slow clients";
  }
  // Every slow connection is cut at the header deadline (3 s from its first byte), not later.
  for (int i = 0; i < k_slow; ++i) {
    const bool closed = slow[i]->closed_within(5s);
    EXPECT_TRUE(closed) << "slow connection " << i << " still open after " << ms_since(start) / 1000
                        << " s";
  }
  EXPECT_LT(ms_since(start), 5000.0);
  stop = true;
  trickle.join();
}

TEST(SlowClients, StalledBodiesAndEndlessHeadersAreCut) {
  TestServer srv(testing::sample_db(true), [](server::ServerOptions& o) { o.timeouts.idle = 1s; });
  const int port = srv.port();
  // A body that stops after 10 of its 1000 bytes: cut after the idle timeout.
  testing::RawConnection stalled;
  ASSERT_TRUE(stalled.connect(port));
  ASSERT_TRUE(stalled.send("POST /api/labels HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                           "\r\nAuthorization: Bearer " + srv.token() +
                           "\r\nContent-Type: application/json\r\nContent-Length: 1000\r\n\r\n"
                           "{\"name\": \""));
  const auto t = Clock::now();
  EXPECT_TRUE(stalled.closed_within(4s));
  EXPECT_GT(ms_since(t), 800.0) << "cut before the idle timeout";
  // Headers without end (each line short, 64 KiB in all): cut at the header size limit.
  testing::RawConnection endless;
  ASSERT_TRUE(endless.connect(port));
  std::string request = "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n";
  while (request.size() < (size_t{80} << 10))
    request += "X-Filler: 0123456789012345678901234567\r\n";
  endless.send(request);  // may fail part-way: the server stops reading
  EXPECT_TRUE(endless.closed_within(4s));
  EXPECT_EQ(endless.received().find("200 OK"), std::string::npos) << endless.received();
  // The server still answers.
  EXPECT_EQ(srv.client().Get("/api/collection")->status, 200);
}

TEST(SlowClients, OneClientsConnectionsAreLimited) {
  TestServer srv(testing::sample_db(true), [](server::ServerOptions& o) {
    o.clients.connections = 4;
    o.threads = 8;
  });
  const int port = srv.port();
  // Client 127.0.0.2 holds its 4 connections open (idle keep-alive).
  std::vector<std::unique_ptr<testing::RawConnection>> held;
  const std::string auth = "Authorization: Bearer " + srv.token() + "\r\n";
  for (int i = 0; i < 4; ++i) {
    held.push_back(std::make_unique<testing::RawConnection>());
    ASSERT_TRUE(held.back()->connect(port, "127.0.0.2"));
    EXPECT_EQ(held.back()->request("GET", "/api/collection", port, auth, "", 5s).status, 200);
  }
  // Its fifth: 429 at once, with a JSON error.
  testing::RawConnection fifth;
  ASSERT_TRUE(fifth.connect(port, "127.0.0.2"));
  const auto refused = fifth.request("GET", "/api/collection", port, auth, "", 5s);
  EXPECT_EQ(refused.status, 429);
  EXPECT_NE(refused.body.find("too many connections"), std::string::npos) << refused.body;
  EXPECT_EQ(refused.headers.at("retry-after"), "1");
  // Other clients are served: the pool has threads left.
  testing::RawConnection other;
  ASSERT_TRUE(other.connect(port, "127.0.0.3"));
  EXPECT_EQ(other.request("GET", "/api/collection", port, auth, "", 5s).status, 200);
  EXPECT_EQ(srv.client().Get("/api/collection")->status, 200);
  // Once it closes one, it may open another.
  held.pop_back();
  std::this_thread::sleep_for(200ms);
  testing::RawConnection again;
  ASSERT_TRUE(again.connect(port, "127.0.0.2"));
  EXPECT_EQ(again.request("GET", "/api/collection", port, auth, "", 5s).status, 200);
}

TEST(SlowClients, RequestRateIsLimitedPerClient) {
  TestServer srv(testing::sample_db(true), [](server::ServerOptions& o) {
    o.clients.burst = 20;
    o.clients.requests_per_second = 2;
  });
  const int port = srv.port();
  const std::string auth = "Authorization: Bearer " + srv.token() + "\r\n";
  testing::RawConnection greedy;
  ASSERT_TRUE(greedy.connect(port, "127.0.0.4"));
  int ok = 0, limited = 0;
  for (int i = 0; i < 30; ++i) {
    const auto a = greedy.request("GET", "/api/collection", port, auth, "", 5s);
    if (a.status == 200) ++ok;
    if (a.status == 429) {
      ++limited;
      EXPECT_EQ(a.headers.at("retry-after"), "1");
      EXPECT_NE(a.body.find("too many requests"), std::string::npos) << a.body;
    }
  }
  // The burst, perhaps one or two refilled in the meantime; the rest refused.
  EXPECT_GE(ok, 20);
  EXPECT_LE(ok, 23);
  EXPECT_EQ(ok + limited, 30);
  // Another address has its own bucket.
  testing::RawConnection polite;
  ASSERT_TRUE(polite.connect(port, "127.0.0.5"));
  EXPECT_EQ(polite.request("GET", "/api/collection", port, auth, "", 5s).status, 200);
}

TEST(SlowClients, AnUploadIsReadWithinItsTimeBudget) {
  TestServer srv(testing::db_copy(false), [](server::ServerOptions& o) {
    o.upload_read_time = std::chrono::milliseconds(1);  // the default is 20 s
  });
  // A valid OFF grid of 120,000 triangles: far more than a millisecond to read.
  std::string off = "OFF\n";
  const int n = 250;
  off += std::to_string(n * n) + " " + std::to_string(2 * (n - 1) * (n - 1)) + " 0\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) off += std::to_string(i) + " " + std::to_string(j) + " 0\n";
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int v = i * n + j;
      off += "3 " + std::to_string(v) + " " + std::to_string(v + 1) + " " + std::to_string(v + n) +
             "\n3 " + std::to_string(v + 1) + " " + std::to_string(v + n + 1) + " " +
             std::to_string(v + n) + "\n";
    }
  const auto r =
      srv.client().Post("/api/shapes?name=grid&format=off", off, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400) << r->body;
  EXPECT_NE(r->body.find("grid.off: reading the file takes longer than"), std::string::npos)
      << r->body;
  // Nothing was added, and the server answers everything else meanwhile.
  EXPECT_EQ(body_json(srv.client().Get("/api/collection"))["shapes"].size(), 30u);
}

}  // namespace
}  // namespace partsynth::server_test
