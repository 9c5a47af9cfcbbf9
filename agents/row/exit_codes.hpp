#pragma once
/// @file
/// @brief The exit codes of `row`, one table for every subcommand (docs/fleet.md, "Exit codes").
///
/// A code means the same in every subcommand that uses it; each subcommand's `--help` footer lists the ones it
/// uses. `row vehicle` adds the lane-change outcomes of fleet::VehicleExit (10, 11).

namespace row::cli {

enum class ExitCode : int {
  ok = 0,
  /// A collision happened (fleet, simulate, experiment trial), a check or a case failed (scenario check, conform),
  /// a file or plot could not be written (experiment).
  failed = 1,
  /// A usage error (a bad option or value: one line on stderr), a bad scenario or set-up (a file that cannot be
  /// read or written, openssl failed).
  usage = 2,
  /// The run failed: a vehicle failed or the fleet stalled (fleet), the clock was lost (vehicle), a benchmark failed.
  run_failed = 3,
  /// Interrupted (SIGINT, SIGTERM); `row bench scale`: measured, but not every vehicle heard every other.
  interrupted = 4,
  /// The scenario's expectations (`expect { }`) were not met (fleet).
  unmet = 5,
};

/// @return the process exit status of `code`.
constexpr int to_int(ExitCode code) noexcept { return static_cast<int>(code); }

}  // namespace row::cli
