#pragma once
/// The --up option shared by `analyze`, `explore` and `synth`: the library's parse_up_axis
/// (src/partsynth/core/up_axis.h), which the Python module uses too.
#include "partsynth/core/up_axis.h"

namespace partsynth::cli {

using partsynth::parse_up_axis;

}  // namespace partsynth::cli
