// Tested by tests/synth/remix_glb_test.cpp (the remix folder and its scripts replayed).
#include "partsynth/synth/remix/remix_report.h"

#include <set>

#include "partsynth/io/atomic_folder.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/synth/export_session_shape.h"
#include "partsynth/synth/remix/contact_sheet.h"
#include "partsynth/synth/remix/png_image.h"
#include "partsynth/synth/remix/thumbnail.h"

namespace partsynth {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const char* standing_rule_name(StandingRule r) {
  return r == StandingRule::on ? "on" : r == StandingRule::off ? "off" : "auto";
}

json options_json(const RemixOptions& o, const CollectionContext& ctx) {
  const RemixThresholds& t = o.thresholds;
  json rel = json::array();
  for (const RemixRelation& r : o.plan.relations)
    rel.push_back(ctx.labels.names[static_cast<size_t>(r.moving_label)] + ":" +
                  ctx.labels.names[static_cast<size_t>(r.staying_label)]);
  json from = json::array();
  for (int s : o.plan.from) from.push_back(ctx.shapes[static_cast<size_t>(s)].name);
  return {{"max_candidates", o.max_candidates > 0 ? o.max_candidates : 50 * o.count},
          {"samples", o.samples},
          {"from", from},
          {"relations", rel},
          {"max_relations", o.plan.max_relations},
          {"k", o.plan.k},
          {"omega", o.plan.omega},
          {"bins", o.plan.bins},
          {"scale", o.plan.scale},
          {"thresholds",
           {{"contact_gap", t.contact_gap},
            {"penetration", t.penetration},
            {"stand_margin", t.stand_margin},
            {"ground_tolerance", t.ground_tolerance},
            {"standing", standing_rule_name(t.standing)},
            {"mahalanobis", t.mahalanobis},
            {"symmetry_lost", t.symmetry_lost},
            {"min_sources", t.min_sources},
            {"novelty", t.novelty},
            {"diversity", t.diversity}}}};
}

json stats_json(const RemixStats& s) {
  json passed = json::object(), share = json::object();
  for (size_t c = 0; c < remix_check_names().size(); ++c) {
    passed[remix_check_names()[c]] = s.passed[c];
    share[remix_check_names()[c]] = s.built > 0 ? static_cast<double>(s.passed[c]) / s.built : 0.0;
  }
  return {{"candidates", s.candidates},
          {"built", s.built},
          {"kept", s.kept},
          {"passed", passed},
          {"share_of_built", share},
          {"standing_applies", s.standing_applies},
          {"collection_standing", s.collection_standing},
          {"build_failures", s.failures}};
}

std::vector<Color> face_colors(const SessionShape& shape, const CollectionContext& ctx) {
  const Eigen::VectorXi& labels = shape.geometry->labels;
  std::vector<Color> c(static_cast<size_t>(labels.size()), Color{0.6f, 0.6f, 0.6f});
  for (Eigen::Index f = 0; f < labels.size(); ++f)
    if (labels[f] >= 0 && labels[f] < ctx.labels.size())
      c[static_cast<size_t>(f)] = ctx.labels.colors[static_cast<size_t>(labels[f])];
  return c;
}

}  // namespace

json remix_script(const RemixShape& s) {
  return {{"comment",
           "partsynth remix: " + s.name + " (candidate " + std::to_string(s.candidate.index) + ")"},
          {"steps", s.candidate.steps}};
}

json remix_to_json(const RemixResult& result, const CollectionContext& ctx, const RemixOptions& o,
                   const std::string& database) {
  json shapes = json::array();
  for (const RemixShape& s : result.kept) {
    const SessionShape& sh = *s.candidate.shape;
    json parts = json::array();
    std::set<std::string> sources;
    for (int p = 0; p < sh.num_parts(); ++p) {
      const PartOrigin& po = sh.part_origin[static_cast<size_t>(p)];
      const int label = sh.graph.parts[static_cast<size_t>(p)].label;
      const std::string src = po.shape >= 0 ? ctx.shapes[static_cast<size_t>(po.shape)].name : "";
      if (!src.empty()) sources.insert(src);
      parts.push_back({{"part", p},
                       {"label", label >= 0 ? json(ctx.labels.names[static_cast<size_t>(label)])
                                            : json(nullptr)},
                       {"source", src},
                       {"source_part", po.part},
                       {"exchanged", po.exchanged}});
    }
    json adjacency = json::array(), symmetry = json::array();
    for (const AdjacencyEdge& e : sh.graph.adjacency) adjacency.push_back({e.p, e.q});
    for (const SymmetryEdge& e : sh.graph.symmetry) symmetry.push_back({e.a, e.b});
    json checks = json::object();
    for (const CheckResult& c : s.checks) checks[c.name] = check_to_json(c);
    shapes.push_back({{"name", s.name},
                      {"file", s.name + ".glb"},
                      {"candidate", s.candidate.index},
                      {"base", s.candidate.steps[0]["shape"]},
                      {"relations", s.candidate.relations},
                      {"sources", sources},
                      {"parts", parts},
                      {"adjacency", adjacency},
                      {"symmetry", symmetry},
                      {"script", remix_script(s)},
                      {"checks", checks},
                      {"notices", s.candidate.notices}});
  }
  return {{"database", database},
          {"seed", o.seed},
          {"count", o.count},
          {"up", {ctx.features.up.x(), ctx.features.up.y(), ctx.features.up.z()}},
          {"options", options_json(o, ctx)},
          {"stats", stats_json(result.stats)},
          {"shapes", shapes}};
}

void write_remix_folder(const fs::path& given, const RemixResult& result,
                        const CollectionContext& ctx, const RemixOptions& o,
                        const std::string& database, bool html, bool force) {
  write_folder_atomically(given, force, [&](const fs::path& tmp) {
    const json doc = remix_to_json(result, ctx, o, database);
    if (html) fs::create_directories(tmp / "thumbs");
    for (const RemixShape& s : result.kept) {
      export_session_shape(tmp / (s.name + ".glb"), *s.candidate.shape, ctx);
      if (!html) continue;
      ThumbnailOptions t;
      t.up = ctx.features.up;
      const RgbImage img =
          render_thumbnail(s.candidate.shape->mesh(), face_colors(*s.candidate.shape, ctx), t);
      write_file_atomically(tmp / "thumbs" / (s.name + ".png"), encode_png(img));
    }
    write_file_atomically(tmp / "remix.json", doc.dump(1) + "\n");
    if (html) write_file_atomically(tmp / "index.html", contact_sheet_html(doc));
  });
}

}  // namespace partsynth
