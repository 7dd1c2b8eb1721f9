// A slider answer can carry the new best fit's mesh (header X-Preview-Mesh, docs/API.md), so the
// viewer draws the preview without a second request; and every steps answer has Server-Timing.
#include <gtest/gtest.h>

#include <regex>

#include "server/base64.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

/// Independent base64 decoder (RFC 4648 with padding).
std::string unbase64(const std::string& s) {
  static const std::string k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (char ch : s) {
    if (ch == '=') break;
    const auto v = k.find(ch);
    EXPECT_NE(v, std::string::npos) << "not base64: " << ch;
    buf = buf << 6 | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>(buf >> bits & 0xff);
    }
  }
  return out;
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(server::base64_encode(""), "");
  EXPECT_EQ(server::base64_encode("f"), "Zg==");
  EXPECT_EQ(server::base64_encode("fo"), "Zm8=");
  EXPECT_EQ(server::base64_encode("foo"), "Zm9v");
  EXPECT_EQ(server::base64_encode("foobar"), "Zm9vYmFy");
  const std::string bytes("\x00\xff\x10\x80\x7f", 5);
  EXPECT_EQ(unbase64(server::base64_encode(bytes)), bytes);
}

httplib::Result post_steps(httplib::Client& c, const std::string& id, const json& body,
                           const std::string* have) {
  httplib::Headers h;
  if (have) h.emplace("X-Preview-Mesh", *have);
  return c.Post(("/api/sessions/" + id + "/steps").c_str(), h, body.dump(), "application/json");
}

TEST(PreviewMesh, SliderAnswerCarriesTheBestFitsMeshUnlessThePageHasIt) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = body_json(c.Post("/api/sessions"))["session"];
  ASSERT_EQ(post_json(c, "/api/sessions/" + id + "/steps",
                      {{"steps",
                        {{{"op", "select_shape"}, {"shape", "chairs_0003"}},
                         {{"op", "select_edge"}, {"edge", "legs:seat"}}}}})
                ->status,
            200);
  const json move = {{"steps", {{{"op", "best_fit"}, {"k", 3}}}}};

  // Without the header: no mesh (the CLI-like answer); with Server-Timing.
  auto r = post_steps(c, id, move, nullptr);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_FALSE(body_json(r).contains("preview_mesh"));
  EXPECT_TRUE(
      std::regex_search(r->get_header_value("Server-Timing"),
                        std::regex(R"(engine;dur=[0-9.]+, state;dur=[0-9.]+, total;dur=[0-9.]+)")))
      << r->get_header_value("Server-Timing");

  // The page has nothing: the first fit's mesh comes along, the same bytes as GET .../mesh.
  const std::string none = "none";
  r = post_steps(c, id, move, &none);
  ASSERT_EQ(r->status, 200) << r->body;
  const json answer = body_json(r);
  const int best = answer["results"][0]["result"][0]["shape"];  // = the collection index here
  ASSERT_TRUE(answer.contains("preview_mesh"));
  EXPECT_EQ(answer["preview_mesh"]["shape"], best);
  EXPECT_EQ(answer["preview_mesh"]["name"], answer["results"][0]["result"][0]["name"]);
  const auto mesh = c.Get(("/api/shapes/" + std::to_string(best) + "/mesh").c_str());
  ASSERT_TRUE(mesh);
  EXPECT_EQ(unbase64(answer["preview_mesh"]["psm1"].get<std::string>()), mesh->body);

  // The page lists it (among others, with an empty entry): nothing is sent.
  const std::string have = "1,," + std::to_string(best) + ",7";
  r = post_steps(c, id, move, &have);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_FALSE(body_json(r).contains("preview_mesh"));

  // A malformed list is a 400 that names the header.
  const std::string bad = "1,x";
  r = post_steps(c, id, move, &bad);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(body_json(r)["error"].get<std::string>().find("X-Preview-Mesh"), std::string::npos);
}

}  // namespace
}  // namespace partsynth::server_test
