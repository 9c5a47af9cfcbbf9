#pragma once
// What a file is, when it is not a regular one: shared by the reading (input_file.cpp) and the writing side
// (output_file.cpp) of row::io. Internal to src/io.

#include <sys/stat.h>

namespace row::io::detail {

/// @return what a file of mode `mode` is, when it is not a regular file ("a FIFO", ...); nullptr for a regular file.
inline const char* not_regular(mode_t mode) noexcept {
  if (S_ISREG(mode)) return nullptr;
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

}  // namespace row::io::detail
