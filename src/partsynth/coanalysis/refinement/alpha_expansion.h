#pragma once
/// Multi-label graph cut by alpha expansion (Boykov, Veksler, Zabih 2001 — the [BBV+01] graph
/// cuts of thesis §3.1.1) for Potts energies, the optimizer of the label refinement.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// E(l) = Σ_i unary(i, l_i) + Σ_e weight_e · [l_a ≠ l_b] over edges e = (a, b).
struct PottsEnergy {
  Eigen::MatrixXd unary;                  ///< #nodes × #labels, finite
  std::vector<std::array<int, 2>> edges;  ///< node pairs (a ≠ b)
  std::vector<double> weights;            ///< per edge, >= 0, finite
};

struct AlphaExpansionOptions {
  int max_cycles = 10;  ///< sweeps over all labels; stops earlier when a sweep changes nothing
};

/// E(labels) of `energy`. @throws PreconditionError on sizes or labels out of range.
double potts_energy(const PottsEnergy& energy, const Eigen::VectorXi& labels);

/// Minimize `energy` by alpha expansion from `initial` (#nodes labels in [0, #labels)). Each
/// expansion move is the binary problem "keep the current label or switch to α", a submodular
/// energy (Potts is a metric) built into an s–t graph after Kolmogorov–Zabih 2004 and solved
/// exactly with Boost.Graph's boykov_kolmogorov_max_flow; a move is kept only when it lowers the
/// energy. The result is a local minimum within a factor 2 of the global one (exact for 2 labels).
/// @throws PreconditionError on inconsistent sizes, labels out of range, negative or non-finite
/// weights.
Eigen::VectorXi alpha_expansion(const PottsEnergy& energy, const Eigen::VectorXi& initial,
                                const AlphaExpansionOptions& options = {});

}  // namespace partsynth
