// Tested by tests/server/remix_api_test.cpp (the remix job over HTTP).
#include "server/remix_job.h"

#include <algorithm>

#include "partsynth/synth/remix/remix.h"
#include "partsynth/synth/remix/remix_report.h"
#include "server/http_json.h"
#include "server/server.h"

namespace partsynth::server {

using nlohmann::json;

RemixOutput::RemixOutput() = default;

bool RemixOutput::ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ready_;
}

json RemixOutput::document() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return doc_;
}

void RemixOutput::finish(json document) {
  std::lock_guard<std::mutex> lock(mutex_);
  doc_ = std::move(document);
  ready_ = true;
}

void RemixStore::put(const std::string& job, std::shared_ptr<RemixOutput> output) {
  std::lock_guard<std::mutex> lock(mutex_);
  outputs_[job] = std::move(output);
  order_.push_back(job);
  while (order_.size() > keep_) {
    outputs_.erase(order_.front());
    order_.erase(order_.begin());
  }
}

std::shared_ptr<RemixOutput> RemixStore::find(const std::string& job) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = outputs_.find(job);
  return it == outputs_.end() ? nullptr : it->second;
}

namespace {

int int_field(const json& body, const char* name, int fallback, int lo, int hi) {
  if (!body.contains(name)) return fallback;
  if (!body[name].is_number_integer() || body[name].get<long>() < lo || body[name].get<long>() > hi)
    throw HttpError(400, std::string("'") + name + "' must be an integer in [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return body[name].get<int>();
}

std::vector<std::string> names_field(const json& body, const char* name) {
  std::vector<std::string> out;
  if (!body.contains(name)) return out;
  if (!body[name].is_array())
    throw HttpError(400, std::string("'") + name + "' must be an array of strings");
  for (const json& v : body[name]) {
    if (!v.is_string())
      throw HttpError(400, std::string("'") + name + "' must be an array of strings");
    out.push_back(v.get<std::string>());
  }
  return out;
}

}  // namespace

std::string start_remix_job(ServerState& state, const json& body) {
  static const std::vector<std::string> known{"kind",          "count",     "seed",
                                              "max_relations", "relations", "from"};
  for (auto it = body.begin(); it != body.end(); ++it)
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
      throw HttpError(400, "unknown field '" + it.key() + "'");
  const auto ctx = state.collection.require_context();
  RemixOptions o;
  o.count = int_field(body, "count", 12, 1, 500);
  o.seed = static_cast<std::uint64_t>(int_field(body, "seed", 1, 0, 1 << 30));
  o.plan.max_relations = int_field(body, "max_relations", o.plan.max_relations, 1, 8);
  try {
    for (const std::string& n : names_field(body, "from"))
      o.plan.from.push_back(ctx->shape_index(n));
    for (const std::string& r : names_field(body, "relations")) {
      const auto c = r.find(':');
      if (c == std::string::npos)
        throw HttpError(400, "'relations': '" + r + "' is not MOVING:STAYING");
      o.plan.relations.push_back(
          {ctx->label_index(r.substr(0, c)), ctx->label_index(r.substr(c + 1))});
    }
  } catch (const UsageError& e) {
    throw HttpError(400, e.what());
  }
  auto output = std::make_shared<RemixOutput>();
  std::string id = state.jobs.start("remix", [ctx, o, output](JobProgress& progress) {
    progress.report(0.0, "remix: building candidates");
    // The callback runs between batches, outside the parallel loops: a cancel stops there.
    const RemixResult r = run_remix(ctx, o, [&](int kept, int considered) {
      progress.check_cancelled();
      progress.report(0.95 * kept / o.count, "remix: " + std::to_string(kept) + " of " +
                                                 std::to_string(o.count) + " kept, " +
                                                 std::to_string(considered) + " candidates");
    });
    progress.report(0.95, "remix: writing the shapes and thumbnails");
    write_remix_folder(output->dir(), r, *ctx, o, "the viewer's collection", /*html=*/true,
                       /*force=*/false);
    output->finish(remix_to_json(r, *ctx, o, "the viewer's collection"));
    progress.report(1.0, "remix: " + std::to_string(r.stats.kept) + " shapes kept of " +
                             std::to_string(r.stats.candidates) + " candidates");
  });
  state.remixes.put(id, output);
  return id;
}

}  // namespace partsynth::server
