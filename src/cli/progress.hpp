// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A one-line progress bar on stderr (voxels done, poses/s, ETA), drawn only on a terminal.

#include "reuleaux/analysis/reachability_builder.hpp"

#include <cstdint>
#include <limits>

namespace reuleaux::cli {

class ProgressBar {
 public:
  /// Draws when `enabled` and stderr is a terminal.
  explicit ProgressBar(bool enabled);
  void update(const BuildProgress& progress);
  /// Ends the line (when anything was drawn).
  void finish();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::uint64_t first_voxels_ = std::numeric_limits<std::uint64_t>::max();
};

/// While alive, SIGINT and SIGTERM set a flag instead of killing the process; the previous
/// handlers are restored on destruction. One at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  InterruptGuard(InterruptGuard&&) = delete;
  InterruptGuard& operator=(InterruptGuard&&) = delete;
  ~InterruptGuard();
  /// The flag the signal handler sets (a cancellation token for the builder).
  [[nodiscard]] const std::atomic<bool>& flag() const noexcept;

 private:
  using Handler = void (*)(int);
  Handler previous_int_;
  Handler previous_term_;
};

}  // namespace reuleaux::cli
