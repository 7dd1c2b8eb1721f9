// Tested by tests/server/remix_api_test.cpp (the remix routes over HTTP).

// The remix side of docs/API.md: a finished remix job's remix.json, thumbnails and GLBs (the job
// itself starts through POST /api/jobs {"kind": "remix"}, remix_job.cpp).
#include <cctype>

#include "partsynth/io/file_bytes.h"
#include "server/remix_job.h"
#include "server/routes.h"

namespace partsynth::server {
namespace {

std::shared_ptr<RemixOutput> ready_output(ServerState& state, const std::string& job) {
  const auto out = state.remixes.find(job);
  if (!out) throw HttpError(404, "no remix job " + job);
  if (!out->ready()) throw HttpError(409, "remix job " + job + " has not finished");
  return out;
}

/// A kept shape's name from the path: remix_NNNN only (nothing that could leave the folder).
std::string shape_name(const std::string& s) {
  if (s.size() < 7 || s.rfind("remix_", 0) != 0) throw HttpError(404, "no remixed shape " + s);
  for (size_t i = 6; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i])))
      throw HttpError(404, "no remixed shape " + s);
  return s;
}

void send_file(const std::filesystem::path& p, const char* type, httplib::Response& res) {
  if (!std::filesystem::exists(p)) throw HttpError(404, "no such remix file");
  res.set_content(read_file_bytes(p), type);
}

}  // namespace

void add_remix_routes(Router& router, ServerState& state) {
  router.add("GET", "/api/remix/([0-9a-f]+)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               send_json(res, ready_output(state, req.matches[1].str())->document());
             });
  router.add("GET", "/api/remix/([0-9a-f]+)/thumbs/([a-z0-9_]+)\\.png",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto out = ready_output(state, req.matches[1].str());
               send_file(out->dir() / "thumbs" / (shape_name(req.matches[2].str()) + ".png"),
                         "image/png", res);
             });
  router.add("GET", "/api/remix/([0-9a-f]+)/([a-z0-9_]+)\\.glb",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto out = ready_output(state, req.matches[1].str());
               send_file(out->dir() / (shape_name(req.matches[2].str()) + ".glb"),
                         "model/gltf-binary", res);
             });
}

}  // namespace partsynth::server
