#include "uavtrack/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace uavtrack {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path) {
  throw std::system_error(errno, std::generic_category(), what + " " + path.string());
}

// Flushes a file's (or a directory's entries') data to the disk: a rename is only as durable as
// what it points to, and the rename itself only once its directory is synced.
void sync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) fail("cannot open to sync", path);
  const int rc = ::fsync(fd);
  ::close(fd);
  // Some filesystems (e.g. certain FUSE mounts) cannot sync directories; the data is synced.
  if (rc != 0 && !(directory && (errno == EINVAL || errno == ENOTSUP))) fail("cannot sync", path);
}

fs::path parent_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

void sync_tree(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() || entry.is_directory())
      sync_path(entry.path(), entry.is_directory());
  sync_path(dir, true);
}

// Swaps two paths in one step; false when the kernel or filesystem cannot (then nothing moved).
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("cannot exchange with", b);
#else
  (void)a, (void)b;
#endif
  return false;
}

}  // namespace

fs::path temporary_sibling(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() / (path.filename().string() + ".partial-" + std::to_string(::getpid()) +
                               "-" + std::to_string(counter++));
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = temporary_sibling(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
      fill(out);
      out.flush();
      if (!out) throw std::runtime_error(tmp.string() + ": write failed");
    }
    sync_path(tmp, false);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  sync_path(parent_of(path), true);
}

void write_text_atomically(const fs::path& path, std::string_view text) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

void replace_directory(const fs::path& staged, const fs::path& target) {
  sync_tree(staged);
  std::error_code ec;
  if (!fs::exists(target)) {
    fs::rename(staged, target);
  } else if (exchange(staged, target)) {
    fs::remove_all(staged, ec);  // now the old content
  } else {
    // No atomic exchange here: a moment without `target` cannot be avoided, only kept short.
    const fs::path old = temporary_sibling(target);
    fs::rename(target, old);
    try {
      fs::rename(staged, target);
    } catch (...) {
      fs::rename(old, target, ec);
      throw;
    }
    fs::remove_all(old, ec);
  }
  sync_path(parent_of(target), true);
}

}  // namespace uavtrack
