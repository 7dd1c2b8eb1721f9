#pragma once
/// SVG scatter plots of a relation's edges (the figures 4.4, 4.5 and 6.2 of the thesis).
#include <string>

#include "partsynth/param/relation.h"

namespace partsynth::cli {

/// An SVG with two panels: left, every edge's scale s (y) against its d_y, d_xz and θ (x), one
/// colour per feature (Figure 4.4); right, the edges' PC scores (PC1 against PC2, or PC1 as a
/// strip with a density curve when the relation has one parameter) (Figures 4.5, 6.2).
std::string relation_plot_svg(const Relation& r, const std::string& title);

}  // namespace partsynth::cli
