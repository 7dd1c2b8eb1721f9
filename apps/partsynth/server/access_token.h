#pragma once
/// The access token of `partsynth serve` (docs/API.md "Trust model"): a random secret the server
/// announces in its URL and checks on every /api request, so that only whoever can read the
/// announcement (the user's terminal) can use the API.
#include <string>
#include <string_view>

namespace partsynth::server {

/// Bytes of a generated token (128 bits, 32 hex digits).
inline constexpr int k_token_bytes = 16;

/// A new token: k_token_bytes from the kernel's CSPRNG (getrandom / /dev/urandom) as lowercase
/// hex. @throws std::runtime_error when no random bytes can be had.
std::string generate_access_token();

/// Why `token` cannot be an access token ("" when it can): 16 to 256 characters of
/// [A-Za-z0-9._~-], so that it fits unchanged in a URL query and an HTTP header.
std::string access_token_problem(std::string_view token);

/// `given == expected`, in time that depends only on their lengths (not on where they differ).
bool tokens_equal(std::string_view given, std::string_view expected);

/// True for an address only this machine can reach: 127.0.0.0/8, ::1 (also as an IPv4-mapped
/// address or in brackets) and "localhost". Any other name or address counts as reachable from
/// the network.
bool is_loopback_host(const std::string& host);

/// True for the wildcard addresses "0.0.0.0" and "::" (every interface).
bool is_wildcard_host(const std::string& host);

}  // namespace partsynth::server
