#pragma once
// FNV-1a, 64 bits: the one hash pdw uses where it needs a cheap, stable fingerprint of bytes
// (a genome's exact bit patterns, a checkpoint's checksum, a config's identity). Not cryptographic:
// it detects damage and mix-ups, not forgery by someone who wants to forge.

#include <cstdint>
#include <string_view>

namespace pdw {

inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ull;

/// FNV-1a of `bytes`, continuing from `h` (start with kFnv1aOffset). Pure, thread-safe.
constexpr std::uint64_t Fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aOffset) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace pdw
