#pragma once
/// Warnings and notices. Library code reports through here; front ends decide where they go.
#include <functional>
#include <string>

namespace partsynth {

/// Where warnings go. Default: stderr as "warning: MSG". Thread-safe to call.
using WarningSink = std::function<void(const std::string&)>;

/// Replace the warning sink (returns the previous one). Pass nullptr to restore the default.
WarningSink set_warning_sink(WarningSink sink);

/// Report a warning (degenerate faces, skipped relations, clamped values …).
void warn(const std::string& message);

}  // namespace partsynth
