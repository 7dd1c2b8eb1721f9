#pragma once
/// Standard base64 (RFC 4648, with padding), for binary data inside a JSON answer.
#include <string>
#include <string_view>

namespace partsynth::server {

std::string base64_encode(std::string_view bytes);

}  // namespace partsynth::server
