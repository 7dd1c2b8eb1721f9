// Tested by tests/server/collection_api_test.cpp (uploads are read through a temporary folder).
#include "server/temp_folder.h"

#include <system_error>

#include "server/random_id.h"

namespace partsynth::server {

TempFolder::TempFolder()
    : path_(std::filesystem::temp_directory_path() / ("partsynth-serve-" + random_hex_id())) {
  std::filesystem::create_directories(path_);
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::replace);
}

TempFolder::~TempFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace partsynth::server
