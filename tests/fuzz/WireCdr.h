#pragma once

// A message as the bytes a DDS reader receives (XCDR2, little endian, the body after the 4-byte
// encapsulation header), decoded the way rmpd's readers decode a received sample (idl/DdsReader):
// Cyclone normalises it on receipt (checks it against the type's ops; a sample that fails is
// dropped), the reader checks its bounds (idl/CdrBounds.h), and only then does Cyclone read it into
// the generated C struct, which idl/'s conversion turns into the C++ message.

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idl/CdrBounds.h"
#include "idl/WireConversions.h"

namespace rmpd::fuzz {

/// XCDR version 2, what rmpd's @appendable types are written in (CDR_ENC_VERSION_2 of Cyclone).
inline constexpr std::uint32_t kXcdr2 = 2;

/** The C sample Cyclone would deliver for `bytes`, or nullptr when Cyclone would drop them. */
template <class M>
std::shared_ptr<typename wire::Traits<M>::Wire> wireSampleFromCdr(const std::uint8_t* data, std::size_t size) {
  using Wire = typename wire::Traits<M>::Wire;
  const dds_topic_descriptor_t* descriptor = wire::Traits<M>::descriptor();
  // Cyclone delivers no empty sample (every one starts with its DHEADER) and none beyond 4 GB.
  if (size == 0 || size > std::numeric_limits<std::uint32_t>::max()) return nullptr;
  const auto size32 = static_cast<std::uint32_t>(size);
  std::vector<char> buffer(data, data + size);  // normalisation byte-swaps in place
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(buffer.data(), &offset, size32, false, kXcdr2, descriptor->m_ops) == nullptr)
    return nullptr;
  if (!wire::cdrBoundsViolation(reinterpret_cast<const unsigned char*>(buffer.data()), size, false, descriptor->m_ops)
           .empty())
    return nullptr;
  auto* sample = static_cast<Wire*>(std::calloc(1, descriptor->m_size));
  dds_istream_t in;
  dds_istream_init(&in, size32, buffer.data(), kXcdr2);
  dds_stream_read(&in, reinterpret_cast<char*>(sample), descriptor->m_ops);
  dds_istream_fini(&in);
  return std::shared_ptr<Wire>(sample, [descriptor](Wire* s) {
    dds_stream_free_sample(s, descriptor->m_ops);
    std::free(s);
  });
}

/** The bytes a DDS writer would send for `message` (the inverse of wireSampleFromCdr). */
template <class M>
std::string cdrOf(const M& message) {
  const typename wire::Traits<M>::OwnedWire owned(message);
  dds_ostream_t out;
  dds_ostream_init(&out, 0, kXcdr2);
  dds_stream_write(&out, reinterpret_cast<const char*>(owned.get()), wire::Traits<M>::descriptor()->m_ops);
  std::string bytes(reinterpret_cast<const char*>(out.m_buffer), out.m_index);
  dds_ostream_fini(&out);
  return bytes;
}

}  // namespace rmpd::fuzz
