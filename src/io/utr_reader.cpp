#include "utr_reader.hpp"

#include <cstring>
#include <string>

#include "uavtrack/core/error.hpp"
#include "utr_format.hpp"

namespace uavtrack::utr {
namespace {

class Reader {
 public:
  Reader(std::span<const std::byte> file, const std::filesystem::path& path)
      : file_(file), path_(path), size_(file.size()) {}

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw InputError(path_, at_byte(offset), what);
  }

  template <class T>
  T at(std::uint64_t offset) const {
    return load<T>(file_.data() + offset);
  }

  void check_header() const {
    if (size_ == 0) fail(0, "empty file");
    if (std::memcmp(file_.data(), kFileMagic, std::min<std::size_t>(size_, 8)) != 0)
      fail(0, "not a uavtrack scan file (wrong magic, expected \"UTRSCANS\")");
    if (size_ < sizeof(FileHeader)) fail(size_, "truncated: the 64-byte file header is incomplete");
    const auto header = at<FileHeader>(0);
    if (header.version > kVersion)
      fail(8, "format version " + std::to_string(header.version) + " is newer than this reader (" +
                  std::to_string(kVersion) + ")");
    if (header.version == 0) fail(8, "format version 0 is invalid");
    if (header_checksum(header) != header.checksum) fail(56, "file header checksum mismatch");
    if (header.header_size != sizeof(FileHeader))
      fail(12, "header size " + std::to_string(header.header_size) + ", expected 64");
  }

  // Returns the footer after checking that the index it points to fits the file exactly.
  Footer check_footer() const {
    const char* no_footer = "truncated: no footer (the writer did not finish)";
    if (size_ < sizeof(FileHeader) + sizeof(Footer)) fail(size_, no_footer);
    const std::uint64_t at_footer = size_ - sizeof(Footer);
    const auto footer = at<Footer>(at_footer);
    if (std::memcmp(footer.magic, kFooterMagic, sizeof footer.magic) != 0) fail(size_, no_footer);
    // Bound the count by the file size before any arithmetic on it can overflow.
    if (footer.scan_count > size_ / sizeof(BlockHeader))
      fail(at_footer + 16, "footer: scan count " + std::to_string(footer.scan_count) +
                               " cannot fit in a file of " + std::to_string(size_) + " bytes");
    const std::uint64_t index_bytes = index_block_bytes(footer.scan_count);
    if (footer.index_offset < sizeof(FileHeader) || footer.index_offset % kAlign != 0 ||
        footer.index_offset > at_footer || at_footer - footer.index_offset != index_bytes)
      fail(at_footer + 8, "footer: index offset " + std::to_string(footer.index_offset) +
                              " does not fit an index of " + std::to_string(footer.scan_count) +
                              " scans before the footer at byte " + std::to_string(at_footer));
    if (hash(file_.data() + footer.index_offset, size_ - 8 - footer.index_offset) !=
        footer.checksum)
      fail(size_ - 8, "footer checksum mismatch (index or footer corrupt)");
    const auto index = at<IndexHeader>(footer.index_offset);
    if (index.magic != kIndexMagic) fail(footer.index_offset, "index block: wrong magic");
    if (index.count != footer.scan_count)
      fail(footer.index_offset + 8, "index block: " + std::to_string(index.count) +
                                        " entries but the footer says " +
                                        std::to_string(footer.scan_count));
    const std::uint64_t entries_bytes = sizeof(IndexHeader) + index.count * sizeof(IndexEntry);
    if (hash(file_.data() + footer.index_offset, entries_bytes) !=
        at<std::uint64_t>(footer.index_offset + entries_bytes))
      fail(footer.index_offset + entries_bytes, "index checksum mismatch");
    return footer;
  }

  ScanBlock check_block(std::uint64_t k, const IndexEntry& entry, std::uint64_t expected_offset,
                        std::uint64_t index_offset, std::uint64_t entry_offset) const {
    const std::string scan = "scan " + std::to_string(k) + ": ";
    if (entry.block_offset != expected_offset)
      fail(entry_offset, scan + "index entry points to byte " + std::to_string(entry.block_offset) +
                             ", expected " + std::to_string(expected_offset));
    if (expected_offset + sizeof(BlockHeader) > index_offset)
      fail(expected_offset, scan + "block header overlaps the index");
    const auto header = at<BlockHeader>(expected_offset);
    if (header.magic != kScanMagic) fail(expected_offset, scan + "wrong block magic");
    if (header_checksum(header) != header.checksum)
      fail(expected_offset + 56, scan + "block header checksum mismatch");
    const std::uint64_t payload_offset = expected_offset + sizeof(BlockHeader);
    const PayloadLayout layout(header.points);
    if (layout.total > index_offset - payload_offset)
      fail(expected_offset + 24, scan + "point count " + std::to_string(header.points) + " needs " +
                                     std::to_string(layout.total) + " bytes but only " +
                                     std::to_string(index_offset - payload_offset) +
                                     " remain before the index");
    if (header.payload_bytes != layout.total)
      fail(expected_offset + 32, scan + "payload size " + std::to_string(header.payload_bytes) +
                                     " does not match " + std::to_string(header.points) +
                                     " points");
    if (header.scan_index != k)
      fail(expected_offset + 8,
           scan + "block header says scan " + std::to_string(header.scan_index));
    if (header.start_ns != entry.start_ns || header.points != entry.points)
      fail(entry_offset, scan + "index entry (start " + std::to_string(entry.start_ns) + " ns, " +
                             std::to_string(entry.points) + " points) disagrees with the block (" +
                             std::to_string(header.start_ns) + " ns, " +
                             std::to_string(header.points) + " points)");
    return {payload_offset, header.start_ns, header.points};
  }

  void check_payload(std::uint64_t k, const ScanBlock& block, const ScanLimits& limits) const {
    const std::string scan = "scan " + std::to_string(k) + ": ";
    const std::uint64_t bytes = PayloadLayout(block.points).total;
    const std::uint64_t stored = at<std::uint64_t>(block.payload_offset - 24);
    if (hash(file_.data() + block.payload_offset, bytes) != stored)
      fail(block.payload_offset, scan + "payload checksum mismatch");
    if (auto problem = check_points(view_of(file_, block), limits))
      fail(block.payload_offset, scan + *problem);
  }

 private:
  std::span<const std::byte> file_;
  const std::filesystem::path& path_;
  std::uint64_t size_;
};

}  // namespace

ScratchVector<ScanBlock> read_blocks(std::span<const std::byte> file,
                                     const std::filesystem::path& path, Verify verify,
                                     const ScanLimits& limits) {
  const Reader reader(file, path);
  reader.check_header();
  const Footer footer = reader.check_footer();

  ScratchVector<ScanBlock> blocks;    // one entry per scan: file-backed when long
  blocks.reserve(footer.scan_count);  // bounded by the file size in check_footer
  std::uint64_t offset = sizeof(FileHeader);
  for (std::uint64_t k = 0; k < footer.scan_count; ++k) {
    const std::uint64_t entry_offset =
        footer.index_offset + sizeof(IndexHeader) + k * sizeof(IndexEntry);
    const auto entry = reader.at<IndexEntry>(entry_offset);
    const ScanBlock block = reader.check_block(k, entry, offset, footer.index_offset, entry_offset);
    if (!blocks.empty() && block.start_ns <= blocks.back().start_ns)
      reader.fail(offset + 16,
                  "scan " + std::to_string(k) + ": start time " + std::to_string(block.start_ns) +
                      " ns is not after the previous scan's " +
                      std::to_string(blocks.back().start_ns) + " ns (scans must be in time order)");
    if (verify == Verify::all) reader.check_payload(k, block, limits);
    blocks.push_back(block);
    offset = block.payload_offset + PayloadLayout(block.points).total;
  }
  if (offset != footer.index_offset)
    reader.fail(offset, std::to_string(footer.index_offset - offset) +
                            " unindexed bytes between the last scan and the index");
  return blocks;
}

namespace {
// The map is page-aligned and every column starts 64-byte aligned in the file.
template <class T>
std::span<const T> column(const std::byte* payload, std::uint64_t offset, std::size_t n) {
  return {reinterpret_cast<const T*>(payload + offset), n};
}
}  // namespace

ScanView view_of(std::span<const std::byte> file, const ScanBlock& block) {
  const PayloadLayout layout(block.points);
  const std::byte* p = file.data() + block.payload_offset;
  const std::size_t n = block.points;
  return {block.start_ns,
          column<float>(p, layout.x, n),
          column<float>(p, layout.y, n),
          column<float>(p, layout.z, n),
          column<std::uint32_t>(p, layout.offset_ns, n),
          column<std::uint8_t>(p, layout.reflectivity, n),
          column<std::uint8_t>(p, layout.tag, n),
          column<std::uint8_t>(p, layout.line, n),
          std::nullopt};
}

std::uint64_t content_checksum(std::span<const std::byte> file, std::span<const ScanBlock> blocks) {
  Hasher hasher;
  for (const ScanBlock& block : blocks) {
    BlockHeader header;
    std::memcpy(&header, file.data() + block.payload_offset - sizeof header, sizeof header);
    hasher.update(&header.payload_checksum, sizeof header.payload_checksum);
    hasher.update(&block.start_ns, sizeof block.start_ns);
    hasher.update(&block.points, sizeof block.points);
  }
  return hasher.digest();
}

}  // namespace uavtrack::utr
