#include "server/Rendezvous.h"

namespace rmpd {

namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * kFnvPrime;
  return hash;
}

// FNV-1a alone mixes the last bytes poorly; the finaliser spreads them over every bit.
std::uint64_t splitmix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t rendezvousWeight(const RequestKey& key, const std::string& serverId) {
  std::uint64_t hash = fnv1a(kFnvOffset, key.clientId.data(), key.clientId.size());
  const unsigned char separator = 0;
  hash = fnv1a(hash, &separator, 1);
  // Byte by byte, least significant first: the same on every host whatever its endianness.
  for (int shift = 0; shift < 64; shift += 8) {
    const auto byte = static_cast<unsigned char>(key.requestId >> shift);
    hash = fnv1a(hash, &byte, 1);
  }
  hash = fnv1a(hash, &separator, 1);
  hash = fnv1a(hash, serverId.data(), serverId.size());
  return splitmix64(hash);
}

std::string rendezvousOwner(const RequestKey& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::uint64_t bestWeight = 0;
  for (const auto& id : candidates) {
    const std::uint64_t weight = rendezvousWeight(key, id);
    if (best.empty() || weight > bestWeight || (weight == bestWeight && id < best)) {
      best = id;
      bestWeight = weight;
    }
  }
  return best;
}

}  // namespace rmpd
