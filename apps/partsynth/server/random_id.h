#pragma once
/// Unguessable ids for sessions and jobs.
#include <string>

namespace partsynth::server {

/// 32 lower-case hex digits (128 bits from std::random_device).
std::string random_hex_id();

}  // namespace partsynth::server
