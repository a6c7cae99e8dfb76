#pragma once
// A read-only private memory map of a whole file (empty files map to an empty span).
#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace uavtrack {

/// A descriptor open for reading on the regular file `path` (the caller closes it). A FIFO,
/// device, socket or directory is InputError "<path>: open: not a regular file (a FIFO)", found
/// without blocking: opening a FIFO for reading waits for a writer, so the check comes first.
int open_regular_file(const std::filesystem::path& path);
/// open_regular_file, closed again: for readers whose library opens the file itself.
void require_regular_file(const std::filesystem::path& path);

class MappedFile {
 public:
  /// InputError "<path>: open: <reason>" when the file cannot be opened or mapped.
  explicit MappedFile(const std::filesystem::path& path);
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  std::size_t size() const { return size_; }
  /// The bytes as text: for files as long as a recording (its ground truth), parsed in place
  /// instead of being read into the heap.
  std::string_view text() const { return {reinterpret_cast<const char*>(data_), size_}; }

  /// Hints the kernel that the range will be read from start to end (read-ahead).
  void advise_sequential() const;

 private:
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace uavtrack
