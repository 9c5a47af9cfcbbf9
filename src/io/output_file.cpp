// write_output: regular files only, checked before and after open(2), written whole.
#include "row/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "file_kind.hpp"

namespace row::io {
namespace {

std::optional<std::string> not_regular(mode_t mode) {
  if (const char* kind = detail::not_regular(mode)) return std::string(kind) + ", not a regular file";
  return std::nullopt;
}

std::optional<std::string> write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::string(std::strerror(n < 0 ? errno : EIO));
    done += static_cast<std::size_t>(n);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> write_output(const std::string& path, const std::string& text) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (auto problem = not_regular(st.st_mode)) return problem;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  if (fd < 0) return std::string(std::strerror(errno));
  std::optional<std::string> problem;
  if (::fstat(fd, &st) != 0) {
    problem = std::strerror(errno);
  } else {
    problem = not_regular(st.st_mode);
  }
  if (!problem) problem = write_all(fd, text);
  if (::close(fd) != 0 && !problem) problem = std::strerror(errno);
  return problem;
}

}  // namespace row::io
