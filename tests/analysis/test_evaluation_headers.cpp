// SPDX-License-Identifier: BSD-3-Clause
// Both evaluation headers in one translation unit: their option types once shared a name
// (two different definitions of one class, an ODR violation that made this file fail to compile).

#include "reuleaux/analysis/base_evaluation.hpp"
#include "reuleaux/analysis/map_evaluation.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace reuleaux {
namespace {

static_assert(!std::is_same_v<MapEvaluationOptions, BaseEvaluationOptions>);

TEST(EvaluationHeaders, BothOptionTypesKeepTheirOwnDefaults) {
  const MapEvaluationOptions map_options;
  const BaseEvaluationOptions base_options;
  EXPECT_EQ(map_options.samples, 100000U);
  EXPECT_EQ(map_options.validator, nullptr);
  EXPECT_EQ(base_options.kind, TaskScoreKind::Reach);
  EXPECT_EQ(base_options.max_branches, 8U);
}

}  // namespace
}  // namespace reuleaux
