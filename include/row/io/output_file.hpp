#pragma once
/// @file
/// @brief Files the project writes for a user (experiment CSVs, comparison.md, calibration.csv, a conformance run's
/// JUnit XML): written only into a regular file or a new one, so that a FIFO, a device or a directory in the file's
/// place is refused with a one-line reason instead of blocking the run or writing into a device.

#include <optional>
#include <string>

namespace row::io {

/// @brief Writes `text` as the whole content of `path`, created (mode 0644 before the umask) or truncated.
///
/// An existing path is checked with stat(2) before it is opened, so a FIFO never blocks the open; it is then opened
/// with O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC and checked again with fstat(2), so that a
/// file swapped between the two calls is refused too.
/// @return std::nullopt when every byte was written and the file closed, or why not in one line without the path
/// (`a FIFO, not a regular file`, `No space left on device`), which the caller names.
std::optional<std::string> write_output(const std::string& path, const std::string& text);

}  // namespace row::io
