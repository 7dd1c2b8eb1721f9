#pragma once
/// The "airplanes" sample family: airliners and fighter jets with fuselage, wings, stabilizers,
/// engines (nacelles or missiles) and wheels (thesis ch. 6: the 15-plane set). See docs/SAMPLE.md.
#include <map>
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

/// Every random design choice of one airplane. The fuselage axis is z (nose at +z), wings span x,
/// y is up; lengths are fractions of the fuselage length 1.
struct AirplaneDesign {
  bool fighter = false;
  // Fuselage: tail cone, cylinder, nose (lathe about z).
  double fuselage_radius = 0, nose_length = 0, tail_length = 0, tail_ratio = 0;
  // Wings (NACA 00xx sections, measured from the fuselage axis).
  double wing_span = 0;  ///< semi-span from the axis to the tip
  double wing_root_chord = 0, wing_taper = 0, wing_sweep = 0, wing_dihedral = 0, wing_thickness = 0;
  double wing_root_le = 0;  ///< z of the root leading edge
  double wing_height = 0;   ///< y of the root chord line
  // Horizontal stabilizers and vertical fin(s).
  double hstab_span = 0, hstab_root_chord = 0, hstab_taper = 0, hstab_sweep = 0, hstab_root_le = 0;
  int fin_count = 1;
  double fin_height = 0, fin_root_chord = 0, fin_taper = 0, fin_sweep = 0, fin_root_le = 0,
         fin_spacing = 0;
  // Engines: nacelles under the wings (airliner) or missiles at the tips/under the wings (fighter).
  int engine_count = 0;
  double engine_radius = 0, engine_length = 0;
  double engine_station_inner = 0, engine_station_outer = 0;  ///< fractions of the semi-span
  double engine_forward = 0;  ///< fraction of the engine ahead of the wing's thickest point
  // Wheels: nose wheel and main wheels under the fuselage.
  int wheel_count = 0;
  double wheel_radius = 0, wheel_width = 0, wheel_track = 0;
};

/// Label names of the airplane family, in collection order.
const std::vector<std::string>& airplane_label_names();

/// Draw one airplane's design from `rng`.
AirplaneDesign draw_airplane(Rng& rng);

/// The design as name -> value (fighter 0/1; 0 for parameters of absent parts).
std::map<std::string, double> airplane_parameters(const AirplaneDesign& d);

/// Build the labelled shape: fuselage, wing_0/1, stabilizer_0.., engine_0.., wheel_0..
/// The airplane rests on the ground (its lowest point at y = 0).
Shape build_airplane(const AirplaneDesign& d, int resolution, const LabelSet& labels,
                     const std::string& name);

}  // namespace partsynth::sample
