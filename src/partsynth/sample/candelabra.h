#pragma once
/// The "candelabra" sample family: a lathed base with arms, 1–5 candles with flames and an
/// optional handle (thesis ch. 6: the COSEG candelabra set). See docs/SAMPLE.md.
#include <map>
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

/// Every random design choice of one candelabrum. The stem is the y axis.
struct CandelabraDesign {
  bool chamberstick = false;  ///< low dish-like base with a short socket (else a tall stand)
  int candle_count = 1;       ///< odd counts put one candle on top of the stem, the rest on arms
  // Base: foot disc, cone, stem; cups for the candles; arms (tubes) for the outer candles.
  double foot_radius = 0, foot_height = 0, cone_height = 0, cone_top_ratio = 0;
  double stem_radius = 0, stem_height = 0;
  double arm_span = 0;      ///< horizontal distance of arm candles from the axis
  double arm_rise = 0;      ///< height of the arm cups above the arm junction
  double arm_dip = 0;       ///< how far the arms sag before rising
  double arm_junction = 0;  ///< distance of the arm junction below the stem top
  double arm_tube = 0, arm_azimuth = 0;
  double cup_ratio = 0, cup_height = 0;  ///< cup radius / candle radius, cup thickness
  // Candles and flames.
  double candle_radius = 0, candle_height = 0, center_candle_scale = 1;
  double flame_height = 0, flame_ratio = 0;  ///< flame radius / candle radius
  // Handle: a half-ring (torus arc) on the stem (upright) or on the foot cone (tilted).
  bool has_handle = false, handle_on_cone = false;
  double handle_size = 0;                       ///< half distance between the two ends
  double handle_aspect = 0;                     ///< outward reach / handle_size
  double handle_tube = 0, handle_position = 0;  ///< position: 0..1 along the free section
};

/// Label names of the candelabra family, in collection order.
const std::vector<std::string>& candelabra_label_names();

/// Draw one candelabrum's design from `rng`.
CandelabraDesign draw_candelabrum(Rng& rng);

/// The design as name -> value (booleans 0/1; 0 for parameters of absent parts).
std::map<std::string, double> candelabrum_parameters(const CandelabraDesign& d);

/// Build the labelled shape: components base, candle_k, flame_k, handle.
Shape build_candelabrum(const CandelabraDesign& d, int resolution, const LabelSet& labels,
                        const std::string& name);

}  // namespace partsynth::sample
