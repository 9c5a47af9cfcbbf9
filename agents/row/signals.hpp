#pragma once
// SIGINT / SIGTERM set one flag that the long-running commands poll. A signal handler can reach nothing but a
// global, so this is the project's one global variable of its own.
#include <atomic>

namespace row::cli {

/// Installs the handlers (idempotent). @return the flag they set.
const std::atomic<bool>& install_stop_handlers();

}  // namespace row::cli
