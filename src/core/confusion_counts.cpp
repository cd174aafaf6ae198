// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/confusion_counts.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace reuleaux {
namespace {

double ratio(std::uint64_t a, std::uint64_t b) noexcept {
  return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
}

}  // namespace

Interval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z) noexcept {
  assert(successes <= trials);
  if (trials == 0) {
    return {};
  }
  const auto n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

void ConfusionCounts::add(bool predicted, bool truth) noexcept {
  if (predicted) {
    ++(truth ? true_positive : false_positive);
  } else {
    ++(truth ? false_negative : true_negative);
  }
}

double ConfusionCounts::accuracy() const noexcept {
  return ratio(true_positive + true_negative, total());
}
double ConfusionCounts::precision() const noexcept {
  return ratio(true_positive, true_positive + false_positive);
}
double ConfusionCounts::recall() const noexcept {
  return ratio(true_positive, true_positive + false_negative);
}
double ConfusionCounts::false_positive_rate() const noexcept {
  return ratio(false_positive, false_positive + true_negative);
}
Interval ConfusionCounts::accuracy_interval() const noexcept {
  return wilson_interval(true_positive + true_negative, total());
}
Interval ConfusionCounts::precision_interval() const noexcept {
  return wilson_interval(true_positive, true_positive + false_positive);
}
Interval ConfusionCounts::recall_interval() const noexcept {
  return wilson_interval(true_positive, true_positive + false_negative);
}
Interval ConfusionCounts::false_positive_rate_interval() const noexcept {
  return wilson_interval(false_positive, false_positive + true_negative);
}

}  // namespace reuleaux
