#include "idl/CdrBounds.h"

#include <dds/ddsc/dds_opcodes.h>

#include <limits>
#include <optional>

namespace rmpd::wire {

namespace {

// Our types nest three deep (Scene > sequence<Mesh> > Mesh); anything deeper is not ours.
constexpr int kMaxDepth = 8;

class Walker {
 public:
  Walker(const unsigned char* body, std::size_t size, bool bigEndian) : data_(body), size_(size), bigEndian_(bigEndian) {}

  /** Walks the sample along `ops`; violation() then says what is wrong, "" when nothing is. */
  void run(const std::uint32_t* ops) {
    try {
      members(ops, 0);
    } catch (const Failed&) {
      // violation_ says why
    }
  }

  const std::string& violation() const { return violation_; }

  /** The 8-byte value after the struct's DHEADER and its leading string; nothing past the end. */
  std::optional<std::uint64_t> valueAfterLeadingString() {
    try {
      u32();  // DHEADER
      string();
      const std::uint64_t first = u32();
      const std::uint64_t second = u32();
      return bigEndian_ ? first << 32 | second : second << 32 | first;
    } catch (const Failed&) {
      return std::nullopt;
    }
  }

 private:
  struct Failed {};

  /** Validates the members of `ops` up to its RTS. */
  void members(const std::uint32_t* ops, int depth) {
    if (depth > kMaxDepth) fail("types nested deeper than " + std::to_string(kMaxDepth));
    while (*ops != DDS_OP_RTS) {
      switch (DDS_OP(*ops)) {
        case DDS_OP_DLC:
          ops = delimited(ops, depth);
          break;
        case DDS_OP_ADR:
          ops = member(ops, depth);
          break;
        default:
          fail("an op kind this check does not know (" + std::to_string(*ops >> 24) + ")");
      }
    }
  }

  [[noreturn]] void fail(const std::string& why) {
    violation_ = why + " at byte " + std::to_string(off_);
    throw Failed{};
  }

  void align(std::size_t alignment) {
    const std::size_t aligned = (off_ + alignment - 1) / alignment * alignment;
    if (aligned > size_) fail("padding runs past the end of the sample");
    off_ = aligned;
  }

  /** Advances over `count` values of `bytes` each (XCDR2 aligns none to more than 4). */
  void skip(std::size_t count, std::size_t bytes) {
    align(bytes < 4 ? bytes : 4);
    if (count > (size_ - off_) / bytes)
      fail(std::to_string(count) + " values of " + std::to_string(bytes) + " bytes run past the end of the sample (" +
           std::to_string(size_ - off_) + " bytes left)");
    off_ += count * bytes;
  }

  std::uint32_t u32() {
    align(4);
    if (size_ - off_ < 4) fail("a 4-byte value runs past the end of the sample");
    const unsigned char* p = data_ + off_;
    off_ += 4;
    return bigEndian_ ? (std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3])
                      : (std::uint32_t{p[3]} << 24 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[1]} << 8 | p[0]);
  }

  void string() {
    const std::uint32_t length = u32();  // with its terminating NUL
    if (length == 0) fail("a string of length 0 (no terminating NUL)");
    if (length > size_ - off_) fail("a string runs past the end of the sample");
    if (data_[off_ + length - 1] != 0) fail("a string without its terminating NUL");
    off_ += length;
  }

  /** An appendable struct: DHEADER, then its members while they are within it; the rest of it
   * (members appended by a newer writer) is skipped, as Cyclone does. */
  const std::uint32_t* delimited(const std::uint32_t* ops, int depth) {
    const std::uint32_t length = u32();
    const std::size_t start = off_;
    if (length > size_ - start) fail("a struct's DHEADER (" + std::to_string(length) + ") runs past the end of the sample");
    const std::size_t end = start + length;
    ++ops;  // the DLC
    while (*ops != DDS_OP_RTS) {
      if (DDS_OP(*ops) != DDS_OP_ADR) fail("an op kind this check does not know (" + std::to_string(*ops >> 24) + ")");
      ops = off_ - start < length ? member(ops, depth) : skippedMember(ops);
      if (off_ > end) fail("a struct's members run past its DHEADER");
    }
    off_ = end;
    return ops;
  }

  /** One ADR op: validates its data and returns the next op. */
  const std::uint32_t* member(const std::uint32_t* ops, int depth) {
    const std::uint32_t insn = ops[0];
    switch (DDS_OP_TYPE(insn)) {
      case DDS_OP_VAL_1BY:
        skip(1, 1);
        return ops + 2;
      case DDS_OP_VAL_BLN: {
        skip(1, 1);
        if (data_[off_ - 1] > 1) fail("a boolean that is neither 0 nor 1");
        return ops + 2;
      }
      case DDS_OP_VAL_2BY:
        skip(1, 2);
        return ops + 2;
      case DDS_OP_VAL_4BY:
        skip(1, 4);
        return ops + 2;
      case DDS_OP_VAL_8BY:
        skip(1, 8);
        return ops + 2;
      case DDS_OP_VAL_ENU: {
        if ((insn & DDS_OP_FLAG_SZ_MASK) >> DDS_OP_FLAG_SZ_SHIFT != 2) fail("an enum not stored in 4 bytes");
        if (u32() > ops[2]) fail("an enum value beyond its last enumerator");
        return ops + 3;
      }
      case DDS_OP_VAL_STR:
        string();
        return ops + 2;
      case DDS_OP_VAL_SEQ:
        return sequence(ops, depth);
      case DDS_OP_VAL_EXT: {
        members(ops + DDS_OP_ADR_JSR(ops[2]), depth + 1);
        const std::uint32_t jump = DDS_OP_ADR_JMP(ops[2]);
        return ops + (jump != 0 ? jump : 3);
      }
      default:
        fail("a member type this check does not know (" + std::to_string(DDS_OP_TYPE(insn)) + ")");
    }
  }

  const std::uint32_t* sequence(const std::uint32_t* ops, int depth) {
    const std::uint32_t insn = ops[0];
    const auto subtype = DDS_OP_SUBTYPE(insn);
    switch (subtype) {
      case DDS_OP_VAL_1BY:
      case DDS_OP_VAL_BLN:
        skip(u32(), 1);
        return ops + 2;
      case DDS_OP_VAL_2BY:
        skip(u32(), 2);
        return ops + 2;
      case DDS_OP_VAL_4BY:
        skip(u32(), 4);
        return ops + 2;
      case DDS_OP_VAL_8BY:
        skip(u32(), 8);  // the 8 bytes an element Cyclone 0.10.2 does not check
        return ops + 2;
      case DDS_OP_VAL_STU: {
        const std::uint32_t length = u32();  // the sequence's DHEADER
        const std::size_t start = off_;
        if (length > size_ - start) fail("a sequence's DHEADER runs past the end of the sample");
        const std::uint32_t count = u32();
        // Every element takes at least its own DHEADER: a count beyond that is refused before
        // the loop, so that a few bytes cannot make this walk run for minutes.
        if (count > (size_ - off_) / 4) fail(std::to_string(count) + " elements cannot fit in the sample");
        const std::uint32_t* elementOps = ops + DDS_OP_ADR_JSR(ops[3]);
        for (std::uint32_t i = 0; i < count; ++i) members(elementOps, depth + 1);
        if (off_ - start > length) fail("a sequence's elements run past its DHEADER");
        const std::uint32_t jump = DDS_OP_ADR_JMP(ops[3]);
        return ops + (jump != 0 ? jump : 4);
      }
      case DDS_OP_VAL_STR: {
        const std::uint32_t length = u32();  // the sequence's DHEADER (strings are not primitive)
        const std::size_t start = off_;
        if (length > size_ - start) fail("a sequence's DHEADER runs past the end of the sample");
        const std::uint32_t count = u32();
        // Every string takes at least its length and its NUL: a count beyond that is refused first.
        if (count > (size_ - off_) / 5) fail(std::to_string(count) + " strings cannot fit in the sample");
        for (std::uint32_t i = 0; i < count; ++i) string();
        if (off_ - start > length) fail("a sequence's strings run past its DHEADER");
        return ops + 2;
      }
      default:
        fail("a sequence element type this check does not know (" + std::to_string(subtype) + ")");
    }
  }

  /** The next op after an ADR whose member the sample does not carry (an older writer's). Cyclone
   * 0.10.2 fills such a member with its default when the sample is read, and aborts the process for
   * a nested struct or a sequence of structs (it cannot default those): a sample that leaves one
   * out is refused here. */
  const std::uint32_t* skippedMember(const std::uint32_t* ops) {
    const bool sequenceOfStructs =
        DDS_OP_TYPE(ops[0]) == DDS_OP_VAL_SEQ && DDS_OP_SUBTYPE(ops[0]) == DDS_OP_VAL_STU;
    if (DDS_OP_TYPE(ops[0]) == DDS_OP_VAL_EXT || sequenceOfStructs)
      fail("the struct ends (DHEADER) before a nested struct or sequence of structs that every writer sends");
    switch (DDS_OP_TYPE(ops[0])) {
      case DDS_OP_VAL_ENU:
        return ops + 3;
      default:
        return ops + 2;
    }
  }

  const unsigned char* data_;
  std::size_t size_;
  bool bigEndian_;
  std::size_t off_ = 0;
  std::string violation_;
};

}  // namespace

std::string cdrBoundsViolation(const unsigned char* body, std::size_t size, bool bigEndian, const std::uint32_t* ops) {
  if (size > std::numeric_limits<std::uint32_t>::max()) return "a sample over 4 GB";
  Walker walker(body, size, bigEndian);
  walker.run(ops);
  return walker.violation();
}

std::optional<std::uint64_t> leadingRequestId(const unsigned char* body, std::size_t size, bool bigEndian) {
  if (size > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return Walker(body, size, bigEndian).valueAfterLeadingString();
}

}  // namespace rmpd::wire
