#include "uavtrack/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <ostream>
#include <random>
#include <set>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace fs = std::filesystem;

namespace {

// "<path>: <what>: <the OS error>", the one-line form of every error.
[[noreturn]] void fail(const std::string& what, const fs::path& path, int error = errno) {
  throw std::system_error(error, std::generic_category(), path.string() + ": " + what);
}

// Flushes a file's (or a directory's entries') data to the disk: a rename is only as durable as
// what it points to, and the rename itself only once its directory is synced.
void sync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) fail("cannot open to sync", path);
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  // Some filesystems (e.g. certain FUSE mounts) cannot sync directories; the data is synced.
  if (rc != 0 && !(directory && (error == EINVAL || error == ENOTSUP)))
    fail("cannot sync", path, error);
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

// 64 bits from the kernel's generator: a name another process cannot guess in advance.
std::uint64_t unpredictable_bits() {
  std::uint64_t bits = 0;
  if (::getrandom(&bits, sizeof bits, 0) == static_cast<ssize_t>(sizeof bits)) return bits;
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

// The writing end of a temporary file: a stream buffer over the descriptor opened exclusively,
// which keeps the OS error of a failed write (ENOSPC, EDQUOT, EIO) for the message.
class FileBuffer : public std::streambuf {
 public:
  explicit FileBuffer(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }
  bool drain() {
    const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < epptr() - pptr()) return std::streambuf::xsputn(s, n);
    // Larger than what is left: straight to the file, not through the buffer.
    if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
    return n;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool write_all(const char* data, std::size_t bytes) {
    while (bytes > 0 && error_ == 0) {
      const ssize_t done = ::write(fd_, data, bytes);
      if (done < 0 && errno == EINTR) continue;
      if (done < 0) error_ = errno;
      if (done <= 0) break;
      data += done;
      bytes -= static_cast<std::size_t>(done);
    }
    return bytes == 0 && error_ == 0;
  }

  int fd_;
  int error_ = 0;
  std::vector<char> buffer_;
};

// Creates a new temporary beside `path` with `create` (false on EEXIST: another name is tried).
template <typename Create>
fs::path create_exclusively(const fs::path& path, const char* what, Create&& create) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path tmp = temporary_sibling(path);
    if (create(tmp)) return tmp;
    if (errno != EEXIST) fail(what, path);
  }
  fail(what, path, EEXIST);
}

// The first write into a directory by this process clears what dead writers left there (only
// once: a sweep writes thousands of files into runs/, each a scan of the folder otherwise).
void clear_stale_once(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<fs::path> cleared;
  const fs::path key = fs::absolute(dir).lexically_normal();
  {
    std::lock_guard lock(mutex);
    if (!cleared.insert(key).second) return;
  }
  remove_stale_partials(dir);
}

// Errors name `path`, the file the user asked for, rather than its temporary.
void write_to(int fd, const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  FileBuffer buffer(fd);
  std::ostream out(&buffer);
  fill(out);
  out.flush();
  if (buffer.error() != 0) fail("write failed", path, buffer.error());
  if (!out) fail("write failed", path, EIO);
  if (::fsync(fd) != 0) fail("cannot sync", path);
}

}  // namespace

fs::path without_trailing_slash(const fs::path& path) {
  fs::path p = path;
  while (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

fs::path temporary_sibling(const fs::path& path) {
  const fs::path p = without_trailing_slash(path);
  char suffix[40];
  std::snprintf(suffix, sizeof suffix, ".partial-%ld-%016llx", static_cast<long>(::getpid()),
                static_cast<unsigned long long>(unpredictable_bits()));
  return p.parent_path() / (p.filename().string() + suffix);
}

void remove_stale_partials(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".partial-");
    if (at == std::string::npos) continue;
    const std::string rest = name.substr(at + 9);  // "<pid>-<hex>"
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash > 9 ||
        rest.find_first_not_of("0123456789") != dash || dash + 1 == rest.size() ||
        rest.size() - dash - 1 > 16 ||
        rest.find_first_not_of("0123456789abcdef", dash + 1) != std::string::npos)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

fs::path create_staging_directory(const fs::path& target) {
  const fs::path dir = without_trailing_slash(target);
  fs::create_directories(parent_of(dir));
  clear_stale_once(parent_of(dir));
  // mkdir fails on anything already there, a link included: the directory is new and ours.
  return create_exclusively(dir, "cannot create its staging directory",
                            [](const fs::path& tmp) { return ::mkdir(tmp.c_str(), 0777) == 0; });
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  if (!path.has_filename() || fs::is_directory(path))
    throw UsageError(path.string() + ": a file is expected, not a directory");
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  clear_stale_once(parent_of(path));
  int fd = -1;
  const fs::path tmp = create_exclusively(path, "cannot create", [&](const fs::path& name) {
    fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    return fd >= 0;
  });
  try {
    write_to(fd, path, fill);
    const int closing = fd;
    fd = -1;
    if (::close(closing) != 0) fail("write failed", path);  // NFS reports a full disk here
    fs::rename(tmp, path);
  } catch (...) {
    if (fd >= 0) ::close(fd);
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

void replace_directory(const fs::path& staged, const fs::path& target_path) {
  const fs::path target = without_trailing_slash(target_path);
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
