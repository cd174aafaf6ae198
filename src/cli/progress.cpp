// SPDX-License-Identifier: BSD-3-Clause
#include "progress.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

namespace reuleaux::cli {
namespace {

// The one piece of global state: a signal handler can reach nothing else.
std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int /*signal*/) { g_interrupted.store(true); }

std::string duration(double s) {
  if (!(s >= 0.0) || s > 1e7) {
    return "--:--";
  }
  const auto total = static_cast<long>(s + 0.5);
  char buffer[32];
  if (total >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60,
                  total % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", total / 60, total % 60);
  }
  return buffer;
}

}  // namespace

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(const BuildProgress& p) {
  if (!enabled_) {
    return;
  }
  if (first_voxels_ == std::numeric_limits<std::uint64_t>::max()) {
    first_voxels_ = p.voxels_done;
  }
  const double fraction = p.voxels_total == 0 ? 1.0
                                              : static_cast<double>(p.voxels_done) /
                                                    static_cast<double>(p.voxels_total);
  const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.poses_this_run) / p.elapsed_s : 0.0;
  const std::uint64_t run_voxels = p.voxels_done - std::min(p.voxels_done, first_voxels_);
  const double eta = run_voxels == 0 ? -1.0
                                     : p.elapsed_s / static_cast<double>(run_voxels) *
                                           static_cast<double>(p.voxels_total - p.voxels_done);
  constexpr int kWidth = 24;
  const auto filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, ' ');
  std::fprintf(stderr, "\r[%s] %5.1f%%  voxels %llu/%llu  %.0f poses/s  ETA %s   ", bar.c_str(),
               100.0 * fraction, static_cast<unsigned long long>(p.voxels_done),
               static_cast<unsigned long long>(p.voxels_total), rate, duration(eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) {
    std::fputc('\n', stderr);
    drawn_ = false;
  }
}

InterruptGuard::InterruptGuard() : previous_int_(nullptr), previous_term_(nullptr) {
  g_interrupted.store(false);
  previous_int_ = std::signal(SIGINT, on_interrupt);
  previous_term_ = std::signal(SIGTERM, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>& InterruptGuard::flag() const noexcept { return g_interrupted; }

}  // namespace reuleaux::cli
