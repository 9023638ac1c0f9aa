#pragma once
// A 64-bit FNV-1a digest of raw bytes, written as "fnv1a64:<16 hex digits>". It guards checkpoints against bit
// rot and truncation (not against tampering) and fingerprints meshes; chaining a digest through `seed` covers
// several pieces in order.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fracas {

inline constexpr std::uint64_t fnvOffsetBasis = 14695981039346656037ull;

inline std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t seed = fnvOffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t hash = seed;
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

inline std::uint64_t fnv1a64(const std::string& text, std::uint64_t seed = fnvOffsetBasis) {
  return fnv1a64(text.data(), text.size(), seed);
}

inline std::string checksumText(std::uint64_t hash) {
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

inline std::string checksumOf(const std::vector<double>& values) {
  return checksumText(fnv1a64(values.data(), values.size() * sizeof(double)));
}

}  // namespace fracas
