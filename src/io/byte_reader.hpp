#pragma once
// Bounds-checked little-endian reads over a byte span: every parser of binary input goes
// through it, so a lying length or count becomes an InputError at its offset, never a read
// past the end or an allocation the input cannot back.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "uavtrack/core/error.hpp"

namespace uavtrack::detail {

class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, const std::filesystem::path& source,
             std::string where, std::uint64_t base_offset = 0)
      : bytes_(bytes), source_(source), where_(std::move(where)), base_(base_offset) {}

  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool at_end() const { return pos_ == bytes_.size(); }

  [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }
  [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const {
    throw InputError(source_, (where_.empty() ? "" : where_ + ", ") + at_byte(base_ + offset),
                     what);
  }

  void need(std::size_t n, const char* what) const {
    if (n > remaining())
      fail(std::string(what) + ": needs " + std::to_string(n) + " bytes, " +
           std::to_string(remaining()) + " left");
  }

  template <class T>
  T read(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }

  const std::uint8_t* take(std::size_t n, const char* what) {
    need(n, what);
    const std::uint8_t* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }

  void skip(std::size_t n, const char* what) { take(n, what); }

  /// A count of items of `item_bytes` each, checked against what is left.
  std::uint32_t count(std::size_t item_bytes, const char* what) {
    const std::size_t at = pos_;
    const auto n = read<std::uint32_t>(what);
    if (item_bytes > 0 && n > remaining() / item_bytes)
      fail_at(at, std::string(what) + ": " + std::to_string(n) + " items of " +
                      std::to_string(item_bytes) + " bytes do not fit in the " +
                      std::to_string(remaining()) + " bytes left");
    return n;
  }

  std::string_view string(const char* what) {
    const std::uint32_t n = count(1, what);
    return {reinterpret_cast<const char*>(take(n, what)), n};
  }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::filesystem::path& source_;
  std::string where_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
};

}  // namespace uavtrack::detail
