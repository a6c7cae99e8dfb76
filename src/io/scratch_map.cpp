#include "scratch_map.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <new>
#include <string>

#include "uavtrack/io/scratch_vector.hpp"

namespace uavtrack {
namespace {

void* map_temporary_file(std::size_t bytes) {
  std::error_code error;
  const std::filesystem::path dir = std::filesystem::temp_directory_path(error);
  if (error) return MAP_FAILED;
  std::string path = (dir / "uavtrack-scratch-XXXXXX").string();
  const int fd = ::mkstemp(path.data());
  if (fd < 0) return MAP_FAILED;
  ::unlink(path.c_str());
  void* map = MAP_FAILED;
  // Blocks reserved up front: a full disk must fail here, not as SIGBUS on a later write.
  if (::posix_fallocate(fd, 0, static_cast<off_t>(bytes)) == 0)
    map = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  return map;
}

// The file's map, or anonymous memory when no file can be made (or its space reserved).
std::byte* map_scratch(std::size_t bytes) {
  void* map = map_temporary_file(bytes);
  if (map == MAP_FAILED)
    map = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED) throw std::bad_alloc();
  return static_cast<std::byte*>(map);
}

}  // namespace

std::shared_ptr<std::byte> scratch_map(std::size_t bytes) {
  if (bytes == 0) return {};
  return {map_scratch(bytes), [bytes](std::byte* p) { ::munmap(p, bytes); }};
}

namespace scratch {

namespace {
bool over_aligned(std::size_t alignment) {
  return alignment > __STDCPP_DEFAULT_NEW_ALIGNMENT__;
}
}  // namespace

void* allocate(std::size_t bytes, std::size_t alignment) {
  if (bytes >= kMinFileBytes) return map_scratch(bytes);  // page-aligned: enough for any type
  if (over_aligned(alignment)) return ::operator new(bytes, std::align_val_t(alignment));
  return ::operator new(bytes);
}

// The unsized deletes: clang declares the sized ones only with -fsized-deallocation.
void deallocate(void* p, std::size_t bytes, std::size_t alignment) noexcept {
  if (bytes >= kMinFileBytes)
    ::munmap(p, bytes);
  else if (over_aligned(alignment))
    ::operator delete(p, std::align_val_t(alignment));
  else
    ::operator delete(p);
}

}  // namespace scratch
}  // namespace uavtrack
