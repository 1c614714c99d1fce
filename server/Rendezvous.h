#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "server/RequestKey.h"

namespace rmpd {

/** Rendezvous (highest-random-weight) hashing, Thaler and Ravishankar 1998: every server that knows
 * the same candidates picks the same one for a request, without talking to the others, and when a
 * candidate leaves only its own requests move. The weight is a fixed 64-bit hash (FNV-1a, then the
 * splitmix64 finaliser) of the request key and the server id, the same on every host. */
std::uint64_t rendezvousWeight(const RequestKey& key, const std::string& serverId);

/** The candidate with the highest weight for `key` (ties, which need equal hashes, go to the smaller
 * id); empty when there is no candidate. */
std::string rendezvousOwner(const RequestKey& key, const std::vector<std::string>& candidates);

}  // namespace rmpd
