// The one hash of the suite: FNV-1a, 64 bits. Not cryptographic: cache keys (the renderer's
// buffers and textures, labgrade's rendered references), variant draws, pixel identity between
// submissions, and the tags that keep two students' file names apart.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace lab {

constexpr uint64_t kFnvOffset = 1469598103934665603ull;
constexpr uint64_t kFnvPrime = 1099511628211ull;

// FNV-1a over bytes: its published values (a seed's variant draw must stay the same across
// versions, so the strings hashed for it use this one).
inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = kFnvOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}
inline uint64_t fnv1a(const std::string& s, uint64_t h = kFnvOffset) { return fnv1a(s.data(), s.size(), h); }

// The same mixing eight bytes at a time (then the tail byte by byte), with a shift that folds the
// high bits back: eight times faster over pixels and vertex arrays. Its values are not FNV-1a's;
// use it for what is compared within one run only.
inline uint64_t fnv1aWide(const void* data, size_t n, uint64_t h = kFnvOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * kFnvPrime;
    h ^= h >> 29;
  }
  for (; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}

}  // namespace lab
