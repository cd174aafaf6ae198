// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Counts of a binary classifier against the truth (positive = reachable) and their rates with
/// Wilson score confidence intervals.

#include <cstdint>

namespace reuleaux {

/// A closed interval [lower, upper] of a proportion.
struct Interval {
  double lower = 0.0;
  double upper = 1.0;
};

/// The 95 % normal quantile used by the intervals below.
inline constexpr double kZ95 = 1.959963984540054;

/// The Wilson score interval of a proportion of `successes` out of `trials` at normal quantile
/// `z` (1.96 for 95 %): centre (p + z^2 / 2n) / (1 + z^2 / n), half-width
/// z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / 4n^2) with p = successes / n. [0, 1] when
/// there are no trials. Precondition: successes <= trials.
[[nodiscard]] Interval wilson_interval(std::uint64_t successes, std::uint64_t trials,
                                       double z = kZ95) noexcept;

/// Confusion counts of predictions against the truth.
struct ConfusionCounts {
  std::uint64_t true_positive = 0;
  std::uint64_t false_positive = 0;
  std::uint64_t true_negative = 0;
  std::uint64_t false_negative = 0;

  [[nodiscard]] std::uint64_t total() const noexcept {
    return true_positive + false_positive + true_negative + false_negative;
  }
  /// Adds one outcome.
  void add(bool predicted, bool truth) noexcept;
  [[nodiscard]] double accuracy() const noexcept;             ///< (TP + TN) / total; 0 if empty
  [[nodiscard]] double precision() const noexcept;            ///< TP / (TP + FP); 0 when undefined
  [[nodiscard]] double recall() const noexcept;               ///< TP / (TP + FN); 0 when undefined
  [[nodiscard]] double false_positive_rate() const noexcept;  ///< FP / (FP + TN); 0 if undefined
  /// Wilson 95 % intervals of the rates above ([0, 1] when undefined).
  [[nodiscard]] Interval accuracy_interval() const noexcept;
  [[nodiscard]] Interval precision_interval() const noexcept;
  [[nodiscard]] Interval recall_interval() const noexcept;
  [[nodiscard]] Interval false_positive_rate_interval() const noexcept;

  friend bool operator==(const ConfusionCounts&, const ConfusionCounts&) = default;
};

}  // namespace reuleaux
