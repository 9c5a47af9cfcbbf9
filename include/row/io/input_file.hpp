#pragma once
/// @file
/// @brief Files the project reads from a user (scenarios, traces, hosts files, vendor XML): opened only when they
/// are regular files, and read only up to a named limit, so that a device, a FIFO or a huge file is refused with a
/// one-line reason instead of blocking or filling the memory (docs/trace.md, "Input files").
///
/// @code
///   auto read = row::io::read_input(path, row::io::max_scenario_bytes);
///   if (auto* error = std::get_if<row::io::InputError>(&read)) { /* report error->reason */ }
///   const std::string& text = std::get<std::string>(read);
/// @endcode

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

namespace row::io {

/// The limits, in one place (docs/trace.md lists them).
inline constexpr std::uint64_t max_scenario_bytes = std::uint64_t{4} << 20;       ///< a scenario file: 4 MiB
inline constexpr std::uint64_t max_hosts_bytes = std::uint64_t{1} << 20;          ///< a hosts file: 1 MiB
inline constexpr std::uint64_t max_vendor_xml_bytes = std::uint64_t{4} << 20;     ///< a vendor XML file: 4 MiB
inline constexpr std::uint64_t max_security_file_bytes = std::uint64_t{1} << 20;  ///< a certificate, key, XML: 1 MiB
/// A trace is read as a stream, record by record (each record is bounded by row::trace::max_record_bytes), so the
/// whole file has no size limit.
inline constexpr std::uint64_t no_size_limit = UINT64_MAX;

/// Why a file is not read, in one line without the path, which the caller names (`a character device, not a
/// regular file`, `No such file or directory`, `5000000 bytes, more than the limit of 4194304 bytes ...`).
struct InputError {
  std::string reason;
};

/// @brief An open regular file for reading; closes its descriptor when destroyed. Movable, not copyable.
class InputFile {
 public:
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&& other) noexcept;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  /// @return the size the file had when it was opened, in bytes.
  std::uint64_t size() const noexcept { return size_; }
  /// @return the path it was opened as.
  const std::string& path() const noexcept { return path_; }
  /// @brief Reads up to `n` bytes into `buffer`, retrying on EINTR.
  /// @return the number of bytes read (0 at the end of the file), or -1 with errno set.
  long read(char* buffer, std::size_t n) noexcept;

 private:
  friend std::variant<InputFile, InputError> open_input(const std::string& path, std::uint64_t max_bytes);
  InputFile(std::string path, int fd, std::uint64_t size) : path_(std::move(path)), fd_(fd), size_(size) {}
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

/// @brief Opens `path` for reading when it is a regular file of at most `max_bytes` bytes.
///
/// The path is checked with stat(2) before it is opened, so a FIFO never blocks the open; it is then opened with
/// O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC and checked again with fstat(2) on the descriptor, so that a file
/// swapped between the two calls is refused too.
/// @return the open file, or why not: the path does not exist or cannot be opened, it is a directory, a FIFO, a
/// character or block device or a socket, or it is larger than `max_bytes`. Never blocks on a FIFO or a device.
std::variant<InputFile, InputError> open_input(const std::string& path, std::uint64_t max_bytes);

/// @brief open_input, then the whole file as text; a file that grows past `max_bytes` while it is read is refused.
/// @return the file's bytes, or why not. Allocates at most `max_bytes` + 1 bytes.
std::variant<std::string, InputError> read_input(const std::string& path, std::uint64_t max_bytes);

}  // namespace row::io
