#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace rmpd::wire {

/** Checks that a received sample's XCDR2 body stays within its bytes, before Cyclone decodes it.
 *
 * Why: Cyclone DDS 0.10.2 (what Debian ships) checks a sequence of 8-byte elements (our
 * sequence<double>) in XCDR2 for half its length — 4 bytes an element — and then reads all 8, so a
 * sample from any peer can make a reader read past the end of the received data (found by the
 * wire_scene and plan_request fuzz targets; the inputs are in tests/fuzz/regressions/). This check
 * walks the type's ops as Cyclone's normaliser does, for the op kinds rmpd's IDL generates (DLC,
 * ADR of 1/4/8-byte values, booleans, enums, strings, sequences of those and of structs, nested
 * structs), with every length checked in full; an op kind it does not know fails it, closed.
 *
 * `body` is the data after the 4-byte encapsulation header, `bigEndian` from that header, `ops`
 * the topic descriptor's m_ops. Returns "" when the sample is within bounds, else what is wrong. */
std::string cdrBoundsViolation(const unsigned char* body, std::size_t size, bool bigEndian, const std::uint32_t* ops);

/** The request_id of a sample of a type that begins `@appendable struct { string client_id; unsigned
 * long long request_id; ...` (PlanRequest, PlanResult, Cancel), read from its first bytes; nothing
 * when they are not all there. The key of those samples is the client_id alone, so a sample that is
 * malformed further on is still answered under its request id by this. */
std::optional<std::uint64_t> leadingRequestId(const unsigned char* body, std::size_t size, bool bigEndian);

}  // namespace rmpd::wire
