#pragma once
/// The "vases" sample family: lathed bodies with optional neck, base and 0–4 handles
/// (thesis ch. 6: the COSEG vase set). See docs/SAMPLE.md.
#include <map>
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

/// Every random design choice of one vase. All parts are coaxial with the y axis.
struct VaseDesign {
  bool cup = false;  ///< short wide open body without neck (else a vase)
  // Body: lathe of r(t) = R * b(t) * (1 + wave sin 2πt), t = 0 bottom .. 1 top, where b rises
  // from bottom_ratio to 1 at belly_position and falls to top_ratio.
  double body_height = 0, body_radius = 0, bottom_ratio = 0, top_ratio = 0, belly_position = 0,
         wave = 0;
  // Neck: on the body's top cap; r(t) = (1-t) r0 + t r_lip - waist min(r0, r_lip) sin πt.
  bool has_neck = false;
  double neck_height = 0, neck_bottom_ratio = 0, neck_lip_ratio = 0, neck_waist = 0;
  // Base (foot): under the body's bottom cap.
  bool has_base = false;
  double base_height = 0, base_bottom_ratio = 0, base_top_ratio = 0;
  // Handles: tubes from an upper attachment (body or neck) out and down to a lower one on the
  // body, evenly spaced around the axis.
  int handle_count = 0;
  bool handle_on_neck = false;
  double handle_radius = 0, handle_top = 0, handle_bottom = 0, handle_reach = 0, handle_azimuth = 0;
};

/// Label names of the vase family, in collection order.
const std::vector<std::string>& vase_label_names();

/// Draw one vase's design from `rng`.
VaseDesign draw_vase(Rng& rng);

/// The design as name -> value (booleans 0/1; 0 for parameters of absent parts).
std::map<std::string, double> vase_parameters(const VaseDesign& d);

/// Build the labelled shape: components body, neck, base, handle_0..
Shape build_vase(const VaseDesign& d, int resolution, const LabelSet& labels,
                 const std::string& name);

}  // namespace partsynth::sample
