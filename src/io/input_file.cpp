// open_input / read_input: regular files only, checked before and after open(2), read within a limit.
#include "row/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <utility>

#include "file_kind.hpp"

namespace row::io {
namespace {

using detail::not_regular;

InputError error(const std::string& why) { return InputError{why}; }

std::optional<InputError> kind_problem(const struct stat& st, std::uint64_t max_bytes) {
  if (const char* kind = not_regular(st.st_mode)) return error(std::string(kind) + ", not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    return error(std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes) +
                 " bytes for this kind of file");
  }
  return std::nullopt;
}

}  // namespace

InputFile::InputFile(InputFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)), size_(other.size_) {}

InputFile& InputFile::operator=(InputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    size_ = other.size_;
  }
  return *this;
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

long InputFile::read(char* buffer, std::size_t n) noexcept {
  for (;;) {
    const ssize_t got = ::read(fd_, buffer, n);
    if (got >= 0 || errno != EINTR) return static_cast<long>(got);
  }
}

std::variant<InputFile, InputError> open_input(const std::string& path, std::uint64_t max_bytes) {
  if (path.empty()) return InputError{"an empty path"};
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0) return error(std::strerror(errno));
  if (auto problem = kind_problem(before, max_bytes)) return *problem;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return error(std::strerror(errno));
  struct stat after {};
  if (::fstat(fd, &after) != 0) {
    const int e = errno;
    ::close(fd);
    return error(std::strerror(e));
  }
  auto problem = kind_problem(after, max_bytes);
  if (!problem && (after.st_dev != before.st_dev || after.st_ino != before.st_ino)) {
    problem = error("replaced by another file while it was opened");
  }
  if (problem) {
    ::close(fd);
    return *problem;
  }
  return InputFile(path, fd, static_cast<std::uint64_t>(after.st_size));
}

std::variant<std::string, InputError> read_input(const std::string& path, std::uint64_t max_bytes) {
  auto opened = open_input(path, max_bytes);
  if (auto* e = std::get_if<InputError>(&opened)) return std::move(*e);
  InputFile& file = std::get<InputFile>(opened);
  std::string text;
  text.reserve(static_cast<std::size_t>(file.size()));
  char buffer[65536];
  for (;;) {
    const long got = file.read(buffer, sizeof buffer);
    if (got < 0) return error(std::strerror(errno));
    if (got == 0) break;
    if (text.size() + static_cast<std::uint64_t>(got) > max_bytes) {
      return error("grew past the limit of " + std::to_string(max_bytes) + " bytes while it was read");
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
  return text;
}

}  // namespace row::io
