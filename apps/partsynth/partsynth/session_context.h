#pragma once
/// The collection context `explore` and `synth` open sessions on (thesis §5.3).
#include <filesystem>
#include <memory>
#include <string>

#include "partsynth/explore/collection_context.h"

namespace partsynth::cli {

/// Open the analyzed database `db` and load its context with the spatial features measured
/// along `up` (the --up option). @throws UsageError / StoreError like load_collection_context.
std::shared_ptr<const CollectionContext> open_session_context(const std::filesystem::path& db,
                                                              const std::string& up);

}  // namespace partsynth::cli
