#pragma once

#include <cstdint>

namespace rmpd {

/** What became of a client's requests (Client::statistics()). */
struct RequestCounts {
  std::uint64_t submitted = 0;
  std::uint64_t answered = 0;    ///< futures completed with a server's result
  std::uint64_t failed = 0;      ///< futures completed with ServiceUnavailable
  std::uint64_t duplicates = 0;  ///< results for a request already answered
  std::uint64_t late = 0;        ///< results for a request that had already failed (timed out)
  std::uint64_t strays = 0;      ///< results for a request id this client never sent
};

}  // namespace rmpd
