// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(AcmFile, SaveLoadRoundTrips) {
  const RobotModel model = io::load_urdf(test::test_data("planar_3r.urdf")).model;
  AllowedCollisionMatrix acm{model.links().size(), {}};
  disable(acm, 0, 2, "Never");
  disable(acm, 1, 2, "Adjacent");
  const auto file = std::filesystem::path(::testing::TempDir()) / "planar.acm.yaml";
  io::save_acm(file, acm, model, {500, 7});
  const AllowedCollisionMatrix back = io::load_acm(file, model);
  EXPECT_EQ(back.link_count, acm.link_count);
  ASSERT_EQ(back.disabled.size(), acm.disabled.size());
  for (std::size_t i = 0; i < acm.disabled.size(); ++i) {
    EXPECT_EQ(back.disabled[i].link1, acm.disabled[i].link1);
    EXPECT_EQ(back.disabled[i].link2, acm.disabled[i].link2);
    EXPECT_EQ(back.disabled[i].reason, acm.disabled[i].reason);
  }
  EXPECT_THAT(io::format_acm(acm, model, {500, 7}), HasSubstr("samples: 500"));
}

TEST(AcmFile, UnknownLinkAndMalformedFilesAreErrors) {
  const RobotModel model = io::load_urdf(test::test_data("planar_3r.urdf")).model;
  const std::string first = model.links()[0].name;
  EXPECT_THAT(
      [&] {
        (void)io::parse_acm("disabled:\n  - [" + first + ", elbow, Never]\n", "r.acm.yaml", model);
      },
      ThrowsMessage<Error>(
          AllOf(HasSubstr("r.acm.yaml: disabled pair 1"), HasSubstr("unknown link 'elbow'"))));
  EXPECT_THAT([&] { (void)io::parse_acm("disabled: [[a, b, c, d]]\n", "r.acm.yaml", model); },
              ThrowsMessage<Error>(HasSubstr("expected [link1, link2, reason]")));
  EXPECT_THAT([&] { (void)io::parse_acm("disabled: [\n", "r.acm.yaml", model); },
              ThrowsMessage<Error>(HasSubstr("r.acm.yaml: malformed YAML at line")));
  EXPECT_THAT([&] { (void)io::parse_acm("pairs: []\n", "r.acm.yaml", model); },
              ThrowsMessage<Error>(HasSubstr("needs a list 'disabled'")));
  EXPECT_THAT([&] { (void)io::load_acm("/nonexistent/x.acm.yaml", model); },
              ThrowsMessage<Error>(HasSubstr("x.acm.yaml: cannot open")));
}

}  // namespace
}  // namespace reuleaux
