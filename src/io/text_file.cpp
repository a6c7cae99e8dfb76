#include "text_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mapped_file.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack {

std::string read_text(const std::filesystem::path& path) {
  const int fd = open_regular_file(path);  // never blocks on a FIFO or a device
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      throw InputError(path, "read", std::strerror(error));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace uavtrack
