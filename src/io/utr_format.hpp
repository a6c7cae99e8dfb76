#pragma once
// The byte layout of scans.utr, shared by the writer and the reader (docs/recording-format.md).
// All integers are little-endian; every block starts at a multiple of 64 bytes so that the float
// columns of a memory map are aligned for SIMD loads.
#include <xxhash.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

namespace uavtrack::utr {

static_assert(std::endian::native == std::endian::little,
              "scans.utr is little-endian and read in place");

inline constexpr std::uint64_t kAlign = 64;
inline constexpr std::uint32_t kVersion = 1;
inline constexpr char kFileMagic[8] = {'U', 'T', 'R', 'S', 'C', 'A', 'N', 'S'};
inline constexpr char kFooterMagic[8] = {'U', 'T', 'R', 'E', 'N', 'D', '\0', '\0'};
inline constexpr std::uint32_t kScanMagic = 0x4e414353;   // "SCAN" as bytes
inline constexpr std::uint32_t kIndexMagic = 0x58444e49;  // "INDX" as bytes

constexpr std::uint64_t align_up(std::uint64_t n) {
  return (n + kAlign - 1) & ~(kAlign - 1);
}

struct FileHeader {  // 64 bytes at offset 0
  char magic[8];
  std::uint32_t version;
  std::uint32_t header_size;  // 64
  std::uint64_t reserved[5];
  std::uint64_t checksum;  // XXH3-64 of the 56 bytes before it
};

struct BlockHeader {    // 64 bytes before each scan's payload
  std::uint32_t magic;  // kScanMagic
  std::uint32_t reserved0;
  std::uint64_t scan_index;
  std::int64_t start_ns;
  std::uint32_t points;
  std::uint32_t reserved1;
  std::uint64_t payload_bytes;
  std::uint64_t payload_checksum;  // XXH3-64 of the payload (padding included)
  std::uint64_t reserved2;
  std::uint64_t checksum;  // XXH3-64 of the 56 bytes before it
};

struct IndexHeader {  // 16 bytes, followed by `count` entries and a u64 XXH3 of both, padded to 64
  std::uint32_t magic;  // kIndexMagic
  std::uint32_t reserved;
  std::uint64_t count;
};

struct IndexEntry {  // 24 bytes
  std::uint64_t block_offset;
  std::int64_t start_ns;
  std::uint32_t points;
  std::uint32_t reserved;
};

struct Footer {  // the last 32 bytes of the file
  char magic[8];
  std::uint64_t index_offset;
  std::uint64_t scan_count;
  std::uint64_t checksum;  // XXH3-64 of the index block and the 24 footer bytes before it
};

static_assert(sizeof(FileHeader) == 64 && sizeof(BlockHeader) == 64);
static_assert(sizeof(IndexHeader) == 16 && sizeof(IndexEntry) == 24 && sizeof(Footer) == 32);

/// Column offsets inside a payload of n points: x y z (float32), offset_ns (u32), reflectivity,
/// tag, line (u8), each starting on a 64-byte boundary.
struct PayloadLayout {
  std::uint64_t float_column;  // bytes of one 4-byte column, padded
  std::uint64_t byte_column;   // bytes of one 1-byte column, padded
  std::uint64_t x, y, z, offset_ns, reflectivity, tag, line, total;

  explicit constexpr PayloadLayout(std::uint64_t n)
      : float_column(align_up(4 * n)),
        byte_column(align_up(n)),
        x(0),
        y(float_column),
        z(2 * float_column),
        offset_ns(3 * float_column),
        reflectivity(4 * float_column),
        tag(4 * float_column + byte_column),
        line(4 * float_column + 2 * byte_column),
        total(4 * float_column + 3 * byte_column) {}
};

/// The index block's size on disk for `count` entries (header, entries, checksum, padding).
constexpr std::uint64_t index_block_bytes(std::uint64_t count) {
  return align_up(sizeof(IndexHeader) + count * sizeof(IndexEntry) + 8);
}

inline std::uint64_t hash(const void* data, std::size_t bytes) {
  return XXH3_64bits(data, bytes);
}

/// Streaming XXH3-64 over pieces (same value as hash() over their concatenation).
class Hasher {
 public:
  Hasher() : state_(XXH3_createState()) {
    if (!state_) throw std::bad_alloc();
    XXH3_64bits_reset(state_);
  }
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  ~Hasher() { XXH3_freeState(state_); }

  void reset() { XXH3_64bits_reset(state_); }
  void update(const void* data, std::size_t bytes) { XXH3_64bits_update(state_, data, bytes); }
  std::uint64_t digest() const { return XXH3_64bits_digest(state_); }

 private:
  XXH3_state_t* state_;
};

/// The checksum stored in the last 8 bytes of a 64-byte header, over the 56 bytes before it.
template <class Header>
std::uint64_t header_checksum(const Header& h) {
  return hash(&h, sizeof(Header) - sizeof(std::uint64_t));
}

/// Reads a trivially copyable T from possibly unaligned bytes.
template <class T>
T load(const std::byte* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

}  // namespace uavtrack::utr
