#include "partsynth/coanalysis/refinement/alpha_expansion.h"

// GCC 12 reports -Wmaybe-uninitialized inside Boost.Graph's edge iterators (boost::optional
// storage) when boykov_kolmogorov_max_flow is instantiated: a known false positive of the header.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<
        boost::vertex_color_t, boost::default_color_type,
        boost::property<boost::vertex_distance_t, long,
                        boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>,
    boost::property<
        boost::edge_capacity_t, double,
        boost::property<boost::edge_residual_capacity_t, double,
                        boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

void validate(const PottsEnergy& e, const Eigen::VectorXi& labels) {
  const Eigen::Index n = e.unary.rows(), L = e.unary.cols();
  if (labels.size() != n)
    throw PreconditionError("graph cut: " + std::to_string(labels.size()) + " labels for " +
                            std::to_string(n) + " nodes");
  if (e.weights.size() != e.edges.size())
    throw PreconditionError("graph cut: " + std::to_string(e.weights.size()) + " weights for " +
                            std::to_string(e.edges.size()) + " edges");
  for (Eigen::Index i = 0; i < n; ++i)
    if (labels[i] < 0 || labels[i] >= L)
      throw PreconditionError("graph cut: node " + std::to_string(i) + " has label " +
                              std::to_string(labels[i]) + " outside [0, " + std::to_string(L) +
                              ")");
  for (size_t k = 0; k < e.edges.size(); ++k) {
    const auto [a, b] = e.edges[k];
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      throw PreconditionError("graph cut: edge " + std::to_string(k) + " has invalid nodes");
    if (!(e.weights[k] >= 0) || !std::isfinite(e.weights[k]))
      throw PreconditionError("graph cut: edge " + std::to_string(k) +
                              " has a negative or non-finite weight");
  }
  if (!e.unary.array().isFinite().all())
    throw PreconditionError("graph cut: non-finite unary costs");
}

/// One expansion move for label alpha: x_i = 1 switches node i to alpha. Returns the new labels.
/// Graph convention: i on the source side ⇔ x_i = 0 (keep); cutting s→i costs E_i(1), i→t costs
/// E_i(0); the pairwise term (B + C − A − D)·(1 − x_a)·x_b is the edge a→b.
Eigen::VectorXi expand(const PottsEnergy& e, const Eigen::VectorXi& labels, int alpha) {
  const long n = static_cast<long>(labels.size());
  Graph g(static_cast<size_t>(n + 2));
  const long s = n, t = n + 1;
  auto cap = boost::get(boost::edge_capacity, g);
  auto rev = boost::get(boost::edge_reverse, g);
  std::vector<double> to_source_cut(static_cast<size_t>(n), 0.0);  // cost when x_i = 1
  std::vector<double> to_sink_cut(static_cast<size_t>(n), 0.0);    // cost when x_i = 0
  for (long i = 0; i < n; ++i) {
    to_sink_cut[static_cast<size_t>(i)] = e.unary(i, labels[i]);
    to_source_cut[static_cast<size_t>(i)] = e.unary(i, alpha);
  }
  const auto add_pair = [&](long a, long b, double c_ab, double c_ba) {
    const auto ab = boost::add_edge(static_cast<size_t>(a), static_cast<size_t>(b), g).first;
    const auto ba = boost::add_edge(static_cast<size_t>(b), static_cast<size_t>(a), g).first;
    cap[ab] = c_ab;
    cap[ba] = c_ba;
    rev[ab] = ba;
    rev[ba] = ab;
  };
  for (size_t k = 0; k < e.edges.size(); ++k) {
    const long a = e.edges[k][0], b = e.edges[k][1];
    const double w = e.weights[k];
    const int la = labels[a], lb = labels[b];
    const double A = la != lb ? w : 0.0;     // (0, 0)
    const double B = la != alpha ? w : 0.0;  // (0, 1)
    const double C = lb != alpha ? w : 0.0;  // (1, 0)
    const double D = 0.0;                    // (1, 1)
    // E = A + (C − A) x_a + (D − C) x_b + (B + C − A − D)(1 − x_a) x_b
    const auto add_unary = [&](long i, double coeff_x1) {
      if (coeff_x1 >= 0)
        to_source_cut[static_cast<size_t>(i)] += coeff_x1;
      else
        to_sink_cut[static_cast<size_t>(i)] -= coeff_x1;
    };
    add_unary(a, C - A);
    add_unary(b, D - C);
    const double pair = B + C - A - D;  // >= 0: Potts is a metric
    if (pair > 0) add_pair(a, b, pair, 0.0);
  }
  for (long i = 0; i < n; ++i) {
    // Subtract the common part so only one terminal edge carries capacity.
    const double m =
        std::min(to_source_cut[static_cast<size_t>(i)], to_sink_cut[static_cast<size_t>(i)]);
    const double cs = to_source_cut[static_cast<size_t>(i)] - m,
                 ct = to_sink_cut[static_cast<size_t>(i)] - m;
    if (cs > 0) add_pair(s, i, cs, 0.0);
    if (ct > 0) add_pair(i, t, ct, 0.0);
  }
  boost::boykov_kolmogorov_max_flow(g, static_cast<size_t>(s), static_cast<size_t>(t));
  auto color = boost::get(boost::vertex_color, g);
  Eigen::VectorXi out = labels;
  for (long i = 0; i < n; ++i)
    if (boost::get(color, static_cast<size_t>(i)) != boost::black_color)
      out[i] = alpha;  // sink side
  return out;
}

}  // namespace

double potts_energy(const PottsEnergy& energy, const Eigen::VectorXi& labels) {
  validate(energy, labels);
  double E = 0;
  for (Eigen::Index i = 0; i < labels.size(); ++i) E += energy.unary(i, labels[i]);
  for (size_t k = 0; k < energy.edges.size(); ++k)
    if (labels[energy.edges[k][0]] != labels[energy.edges[k][1]]) E += energy.weights[k];
  return E;
}

Eigen::VectorXi alpha_expansion(const PottsEnergy& energy, const Eigen::VectorXi& initial,
                                const AlphaExpansionOptions& options) {
  validate(energy, initial);
  Eigen::VectorXi labels = initial;
  if (labels.size() == 0) return labels;
  double E = potts_energy(energy, labels);
  const int L = static_cast<int>(energy.unary.cols());
  for (int cycle = 0; cycle < options.max_cycles; ++cycle) {
    bool changed = false;
    for (int alpha = 0; alpha < L; ++alpha) {
      Eigen::VectorXi candidate = expand(energy, labels, alpha);
      const double Ec = potts_energy(energy, candidate);
      if (Ec < E - 1e-9 * (1.0 + std::abs(E))) {
        labels = std::move(candidate);
        E = Ec;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return labels;
}

}  // namespace partsynth
