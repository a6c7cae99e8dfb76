// ROS bag 2.0 (wiki.ros.org/Bags/Format/2.0): after the 13-byte version line, records of u32
// header length, header (u32-length "name=value" fields), u32 data length, data. A chunk's data
// is itself a sequence of records (read in place by rosbag when uncompressed); the bag header,
// chunk infos and index records point at records by file or chunk offset.
#include "bag_records.hpp"

#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

constexpr std::uint64_t kVersionLineSize = 13;  // "#ROSBAG V2.0\n"
constexpr std::uint64_t kIndexEntrySize = 12;   // time (u32 sec, u32 nsec), u32 offset
// rosbag allocates a compressed chunk's stated size before decompressing it; chunks are
// written at ~768 KB, so this only rejects sizes no recorder writes.
constexpr std::uint64_t kMaxChunkSize = std::uint64_t{1} << 30;
const std::string kBagHeaderOp = "\x03", kChunkOp = "\x05", kChunkInfoOp = "\x06",
                  kIndexOp = "\x04", kConnectionOp = "\x07";

std::uint64_t little_endian(std::string_view bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = bytes.size(); i-- > 0;) v = v << 8 | static_cast<unsigned char>(bytes[i]);
  return v;
}

struct Record {
  std::uint64_t start = 0, data = 0;
  std::uint32_t data_size = 0;
  std::string fields;
  std::uint64_t end() const { return data + data_size; }
};

class BagChecker {
 public:
  BagChecker(const std::filesystem::path& path) : in_(path, std::ios::binary), path_(path) {}

  void check() {
    if (!in_) throw InputError(path_, "open", "cannot read the file");
    const std::uint64_t size = std::filesystem::file_size(path_);
    if (size < kVersionLineSize) throw InputError(path_, "version line", "not a ROS bag");
    std::uint64_t index_pos = 0, last_chunk = 0;
    std::vector<std::uint64_t> chunk_positions;
    for (std::uint64_t at = kVersionLineSize; at < size;) {
      const Record r = read_record(at, size);
      records_.insert(at);
      const std::string op = field(r.fields, "op");
      if (op == kBagHeaderOp) index_pos = little_endian(field(r.fields, "index_pos"));
      if (op == kChunkOp) last_chunk = check_chunk(r);
      if (op == kChunkInfoOp)
        chunk_positions.push_back(little_endian(field(r.fields, "chunk_pos")));
      if (op == kIndexOp) check_index(r, last_chunk);
      at = r.end();
    }
    if (index_pos != 0 && !records_.count(index_pos))  // 0: unindexed, which rosbag reports
      throw InputError(path_, "bag header", "index_pos is not at a record");
    for (const std::uint64_t pos : chunk_positions)
      if (!chunks_.count(pos)) throw InputError(path_, at_byte(pos), "chunk_pos is not at a chunk");
  }

 private:
  std::ifstream in_;
  const std::filesystem::path& path_;
  std::set<std::uint64_t> records_;  // top-level record starts
  // Chunk start -> for an uncompressed chunk, its records' offsets in its data.
  std::map<std::uint64_t, std::optional<std::set<std::uint64_t>>> chunks_;

  std::string bytes(std::uint64_t at, std::uint64_t size) {
    std::string s(size, '\0');
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(s.data(), static_cast<std::streamsize>(size));
    if (!in_) throw InputError(path_, at_byte(at), "unexpected end of file");
    return s;
  }

  /// The record at `at`, which must lie within [at, end) with well-framed header fields
  /// (ros::Header::parse reads a field's length unchecked).
  Record read_record(std::uint64_t at, std::uint64_t end) {
    Record r;
    r.start = at;
    if (end - at < 4) throw InputError(path_, at_byte(at), "record runs past its end");
    const std::uint64_t header_size = little_endian(bytes(at, 4));
    if (header_size > end - at - 4 || end - at - 4 - header_size < 4)
      throw InputError(path_, at_byte(at), "record header runs past its end");
    r.fields = bytes(at + 4, header_size);
    r.data = at + 8 + header_size;
    r.data_size = static_cast<std::uint32_t>(little_endian(bytes(r.data - 4, 4)));
    if (r.data_size > end - r.data)
      throw InputError(path_, at_byte(at), "record data runs past its end");
    if (!framed(r.fields)) throw InputError(path_, at_byte(at), "record header is malformed");
    // A connection's data is a header too (topic, type, md5sum, definition).
    if (field(r.fields, "op") == kConnectionOp && !framed(bytes(r.data, r.data_size)))
      throw InputError(path_, at_byte(at), "connection record is malformed");
    return r;
  }

  std::uint64_t check_chunk(const Record& chunk) {
    auto& records = chunks_[chunk.start];
    if (field(chunk.fields, "compression") != "none") {
      if (little_endian(field(chunk.fields, "size")) > kMaxChunkSize)
        throw InputError(path_, at_byte(chunk.start), "chunk larger than 1 GiB");
      return chunk.start;
    }
    records.emplace();
    for (std::uint64_t at = chunk.data; at < chunk.end(); at = read_record(at, chunk.end()).end())
      records->insert(at - chunk.data);
    return chunk.start;
  }

  /// rosbag reads an index's entries by its count, and a message at each entry's offset.
  void check_index(const Record& index, std::uint64_t chunk) {
    const std::uint64_t count = little_endian(field(index.fields, "count"));
    if (count > index.data_size / kIndexEntrySize || count * kIndexEntrySize != index.data_size)
      throw InputError(path_, at_byte(index.start), "index count does not match its size");
    const auto it = chunks_.find(chunk);
    if (it == chunks_.end() || !it->second) return;  // compressed: rosbag bounds the buffer
    const std::string entries = bytes(index.data, index.data_size);
    for (std::uint64_t k = 0; k < count; ++k)
      if (!it->second->count(little_endian(std::string_view(entries).substr(k * 12 + 8, 4))))
        throw InputError(path_, at_byte(index.start), "index entry is not at a chunk record");
  }

  static std::uint64_t field_size(const std::string& fields, std::size_t at) {
    return little_endian(std::string_view(fields).substr(at, 4));
  }

  /// Every field's length lies within the header, which they fill exactly.
  static bool framed(const std::string& fields) {
    std::size_t at = 0;
    while (fields.size() - at >= 4) {
      const std::uint64_t size = field_size(fields, at);
      at += 4;
      if (size > fields.size() - at) return false;
      at += size;
    }
    return at == fields.size();
  }

  /// The value of a header field of framed fields; empty when absent.
  static std::string field(const std::string& fields, const std::string& name) {
    for (std::size_t at = 0; fields.size() - at >= 4;) {
      const std::string_view entry(fields.data() + at + 4, field_size(fields, at));
      if (entry.size() > name.size() && entry.substr(0, name.size()) == name &&
          entry[name.size()] == '=')
        return std::string(entry.substr(name.size() + 1));
      at += 4 + entry.size();
    }
    return {};
  }
};

}  // namespace

void check_bag_records(const std::filesystem::path& bag) {
  BagChecker(bag).check();
}

}  // namespace uavtrack
