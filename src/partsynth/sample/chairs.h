#pragma once
/// The "chairs" sample family: four-legged chairs, single-pedestal chairs and benches
/// (thesis ch. 6: the COSEG chair set of chairs and benches). See docs/SAMPLE.md.
#include <map>
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

enum class ChairKind : int { four_legged = 0, pedestal = 1, bench = 2 };

/// Every random design choice of one chair (lengths in model units, angles in radians).
/// The seat is centred on the y axis; +z is the front, the back stands at -z.
struct ChairDesign {
  ChairKind kind = ChairKind::four_legged;
  // Seat: a rounded box whose top surface is at seat_height in its centre, dished by seat_dish.
  double seat_width = 0, seat_depth = 0, seat_thickness = 0, seat_height = 0;
  double seat_dish = 0, seat_corner_radius = 0, seat_bevel = 0;
  // Back: a rounded box standing on the rear of the seat (or fixed to its rear face), leaning
  // back by back_tilt.
  bool has_back = false;
  double back_width = 0, back_height = 0, back_thickness = 0, back_tilt = 0, back_curve = 0;
  bool back_behind = false;  ///< mounted against the seat's rear face (else standing on the seat)
  double back_inset =
      0;  ///< on-seat backs: distance of the back's rear face from the seat's rear edge
  // Arms: two swept tubes from the seat front up, then back into the back.
  bool has_arms = false;
  double arm_height = 0, arm_radius = 0;
  // Legs (four-legged chairs and benches).
  int leg_count = 0;
  bool leg_square = false;
  double leg_radius = 0;  ///< top radius (round) or half side (square)
  double leg_taper = 1;   ///< bottom / top size
  double leg_splay = 0;   ///< outward tilt
  double leg_inset = 0;   ///< leg-top centre distance from the seat's side edges
  // Pedestal (one lathe part: star or disc base, column, top plate).
  double column_radius = 0, base_radius = 0, base_height = 0, plate_radius = 0;
  int base_prongs = 0;  ///< 0 = round disc base, 5 = five-pronged star
};

/// Label names of the chair family, in collection order.
const std::vector<std::string>& chair_label_names();

/// Draw one chair's design from `rng` (independent of mesh resolution).
ChairDesign draw_chair(Rng& rng);

/// The design as name -> value (booleans 0/1, kind 0/1/2; 0 for parameters of absent parts).
std::map<std::string, double> chair_parameters(const ChairDesign& d);

/// Build the labelled shape: components seat, back, arm_0/arm_1, leg_0.. or pedestal.
Shape build_chair(const ChairDesign& d, int resolution, const LabelSet& labels,
                  const std::string& name);

}  // namespace partsynth::sample
