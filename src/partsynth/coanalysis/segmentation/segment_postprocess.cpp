// Tested by tests/coanalysis/segmentation/ncuts_segmentation_test.cpp (segment counts and
// connectivity of every method).
#include "partsynth/coanalysis/segmentation/segment_postprocess.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "partsynth/coanalysis/segmentation/spectral_embedding.h"
#include "partsynth/core/error.h"

namespace partsynth {

void check_segment_request(const std::string& algorithm, const Shape& shape, int n_segments) {
  const int nf = shape.num_faces();
  const std::string who = algorithm + ": shape " + (shape.name.empty() ? "?" : shape.name);
  if (nf < 1) throw PreconditionError(who + ": the mesh has no faces");
  if (n_segments < 1)
    throw PreconditionError(who + ": the number of segments must be >= 1, got " +
                            std::to_string(n_segments));
  if (n_segments > nf)
    throw UsageError(who + ": cannot make " + std::to_string(n_segments) +
                     " segments of a mesh with " + std::to_string(nf) + " faces");
}

std::vector<int> segments_per_component(const AffinityGraph& g, int n_segments) {
  const int c = g.num_components;
  std::vector<double> area(c, 0.0);
  std::vector<int> faces(c, 0);
  for (int f = 0; f < g.n; ++f) area[g.component[f]] += g.area[f], ++faces[g.component[f]];
  return allocate_segments(std::move(area), faces, n_segments);
}

std::vector<int> allocate_segments(std::vector<double> area, const std::vector<int>& faces,
                                   int n_segments) {
  const int c = static_cast<int>(area.size());
  double total = std::accumulate(area.begin(), area.end(), 0.0);
  if (!(total > 0)) {
    total = 0;
    for (int i = 0; i < c; ++i) area[i] = faces[i], total += faces[i];
  }
  std::vector<int> k(c, 1);
  int extra = std::max(0, n_segments - c);
  // Largest remainder on the ideal shares n·area/total − 1, capped at the face count.
  while (extra > 0) {
    int best = -1;
    double best_deficit = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < c; ++i) {
      if (k[i] >= faces[i]) continue;
      const double deficit = n_segments * area[i] / total - k[i];
      if (deficit > best_deficit) best_deficit = deficit, best = i;
    }
    if (best < 0) break;
    ++k[best];
    --extra;
  }
  return k;
}

int compact_labels(std::vector<int>& labels) {
  std::unordered_map<int, int> id;
  for (int& l : labels) {
    auto it = id.find(l);
    if (it == id.end()) it = id.emplace(l, static_cast<int>(id.size())).first;
    l = it->second;
  }
  return static_cast<int>(id.size());
}

int split_disconnected(const AffinityGraph& g, std::vector<int>& labels) {
  std::vector<int> out(g.n, -1), stack;
  int next = 0;
  for (int s = 0; s < g.n; ++s) {
    if (out[s] >= 0) continue;
    out[s] = next;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int k = g.offset[f]; k < g.offset[f + 1]; ++k) {
        const int o = g.nbr[k];
        if (out[o] < 0 && labels[o] == labels[f]) out[o] = next, stack.push_back(o);
      }
    }
    ++next;
  }
  labels = std::move(out);
  return next;
}

void merge_small_segments(const AffinityGraph& g, std::vector<int>& labels, int target,
                          double min_area_fraction) {
  const int k = compact_labels(labels);
  std::vector<double> area(k, 0.0), comp_area(g.num_components, 0.0);
  std::vector<int> comp(k, 0);
  for (int f = 0; f < g.n; ++f) {
    area[labels[f]] += g.area[f];
    comp[labels[f]] = g.component[f];
    comp_area[g.component[f]] += g.area[f];
  }
  std::vector<std::unordered_map<int, double>> adj(k);
  for (int f = 0; f < g.n; ++f)
    for (int e = g.offset[f]; e < g.offset[f + 1]; ++e) {
      const int a = labels[f], b = labels[g.nbr[e]];
      if (a != b) adj[a][b] += g.w[e];
    }
  std::vector<int> parent(k);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> alive(k, 1);
  int count = k;
  while (true) {
    // The smallest piece that still has a neighbour; forced when below the area floor.
    int pick = -1;
    for (int s = 0; s < k; ++s) {
      if (!alive[s] || adj[s].empty()) continue;
      if (pick < 0 || area[s] < area[pick]) pick = s;
    }
    if (pick < 0) break;
    const bool tiny = area[pick] < min_area_fraction * comp_area[comp[pick]];
    if (!tiny && count <= target) break;
    int into = -1;
    double best = -1;
    for (const auto& [u, w] : adj[pick])
      if (w > best || (w == best && u < into)) best = w, into = u;
    // Merge pick into `into`.
    for (const auto& [u, w] : adj[pick]) {
      adj[u].erase(pick);
      if (u == into) continue;
      adj[into][u] += w;
      adj[u][into] += w;
    }
    adj[pick].clear();
    alive[pick] = 0;
    parent[pick] = into;
    area[into] += area[pick];
    --count;
  }
  auto root = [&](int s) {
    while (parent[s] != s) s = parent[s];
    return s;
  };
  for (int& l : labels) l = root(l);
  compact_labels(labels);
}

void enforce_segment_count(const AffinityGraph& g, std::vector<int>& labels, int target,
                           double min_area_fraction) {
  split_disconnected(g, labels);
  merge_small_segments(g, labels, target, min_area_fraction);
  for (int round = 0; round < 4 * target; ++round) {
    const int k = compact_labels(labels);
    if (k >= target) break;
    std::vector<double> area(k, 0.0);
    std::vector<int> size(k, 0);
    for (int f = 0; f < g.n; ++f) area[labels[f]] += g.area[f], ++size[labels[f]];
    int pick = -1;
    for (int s = 0; s < k; ++s)
      if (size[s] >= 2 && (pick < 0 || area[s] > area[pick])) pick = s;
    if (pick < 0) break;
    std::vector<int> faces;
    for (int f = 0; f < g.n; ++f)
      if (labels[f] == pick) faces.push_back(f);
    const Bisection b = fiedler_bisection(g, faces);
    if (!b.ok) break;
    for (size_t i = 0; i < faces.size(); ++i)
      if (b.side[i]) labels[faces[i]] = k;
    split_disconnected(g, labels);
    // Keep the new split; only fragments beyond the target merge back.
    merge_small_segments(g, labels, std::max(target, k + 1), 0.0);
  }
  compact_labels(labels);
}

}  // namespace partsynth
