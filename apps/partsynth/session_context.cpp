// Tested by tests/synth/cli_test.cpp (`explore` and `synth` open their session through it).
#include "partsynth/session_context.h"

#include "partsynth/store/database.h"
#include "partsynth/up_axis.h"

namespace partsynth::cli {

std::shared_ptr<const CollectionContext> open_session_context(const std::filesystem::path& db,
                                                              const std::string& up) {
  SpatialFeatureOptions features;
  features.up = parse_up_axis(up);
  const Database database = Database::open(db);
  return std::make_shared<const CollectionContext>(load_collection_context(database, features));
}

}  // namespace partsynth::cli
