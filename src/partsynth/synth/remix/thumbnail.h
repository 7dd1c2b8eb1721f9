#pragma once
/// Thumbnails of shapes without a GPU: a z-buffer software rasterizer (orthographic three-quarter
/// view, flat Lambert shading with per-face colors, 2 × 2 supersampling), for the remix contact
/// sheet.
#include <Eigen/Core>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/mesh.h"
#include "partsynth/synth/remix/png_image.h"

namespace partsynth {

struct ThumbnailOptions {
  int size = 160;                                            ///< width and height in pixels
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();             ///< drawn pointing up
  double azimuth_degrees = 215.0, elevation_degrees = 20.0;  ///< view direction about `up`
};

/// Render the faces of `mesh`, face f in colors[f] (RGB in [0, 1]), fitted to the image on a
/// white background.
RgbImage render_thumbnail(const Mesh& mesh, const std::vector<Color>& colors,
                          const ThumbnailOptions& options = {});

}  // namespace partsynth
