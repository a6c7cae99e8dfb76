#pragma once
// Parsing and verification of scans.utr in place (a memory map): nothing is allocated before
// the sizes it depends on have been checked against the file size.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "scan_checks.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack::utr {

struct ScanBlock {
  std::uint64_t payload_offset;  // from the start of the file, a multiple of 64
  std::int64_t start_ns;
  std::uint32_t points;
};

/// Checks the structure (header, footer, index, every block header against its index entry,
/// sizes, time order) and, with Verify::all, every payload checksum and point value.
/// Throws InputError(path, "byte N", what).
ScratchVector<ScanBlock> read_blocks(std::span<const std::byte> file,
                                     const std::filesystem::path& path, Verify verify,
                                     const ScanLimits& limits);

/// The scan's columns inside `file` (no copies).
ScanView view_of(std::span<const std::byte> file, const ScanBlock& block);

/// XXH3-64 over every block's stored payload checksum, start stamp and point count: a hash of
/// the scans' content without reading the payloads again.
std::uint64_t content_checksum(std::span<const std::byte> file, std::span<const ScanBlock> blocks);

}  // namespace uavtrack::utr
