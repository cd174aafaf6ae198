// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(AllowedCollisionMatrix, DisableEnableKeepsPairsSortedAndUnique) {
  AllowedCollisionMatrix acm{5, {}};
  disable(acm, 3, 1, "Never");
  disable(acm, 0, 4, "Adjacent");
  disable(acm, 1, 3, "Always");  // already there: the first reason stays
  ASSERT_EQ(acm.disabled.size(), 2U);
  EXPECT_EQ(acm.disabled[0].link1, 0U);
  EXPECT_EQ(acm.disabled[1].link1, 1U);
  EXPECT_EQ(acm.disabled[1].link2, 3U);
  EXPECT_EQ(find_entry(acm, 3, 1)->reason, "Never");
  EXPECT_TRUE(is_disabled(acm, 4, 0));
  EXPECT_TRUE(is_disabled(acm, 2, 2));
  EXPECT_FALSE(is_disabled(acm, 1, 2));
  enable(acm, 1, 3);
  EXPECT_FALSE(is_disabled(acm, 3, 1));
}

TEST(AllowedCollisionMatrix, Ur5AdjacencyMatchesTheSrdfAdjacentPairs) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel model = io::load_urdf(test::shared_robot("ur5/ur5.urdf")).model;
  const SemanticModel srdf = io::load_srdf(test::shared_robot("ur5/ur5.srdf"), model);
  const AllowedCollisionMatrix adjacent = adjacent_links_matrix(model);
  std::size_t srdf_adjacent = 0;
  for (const LinkPair& p : srdf.disabled_collisions) {
    if (p.reason == "Adjacent") {
      ++srdf_adjacent;
      EXPECT_TRUE(is_disabled(adjacent, model.link_index(p.link1), model.link_index(p.link2)))
          << p.link1 << " / " << p.link2;
    }
  }
  // Seven links with geometry in a serial chain: exactly the six parent/child pairs.
  EXPECT_EQ(srdf_adjacent, 6U);
  EXPECT_EQ(adjacent.disabled.size(), 6U);
}

TEST(AllowedCollisionMatrix, PandaFixedSiblingsAreAdjacentAndSrdfDefaultsApply) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel model = io::load_urdf(test::shared_robot("panda/panda.urdf")).model;
  const SemanticModel srdf = io::load_srdf(test::shared_robot("panda/panda.srdf"), model);
  AllowedCollisionMatrix acm = adjacent_links_matrix(model);
  const auto l = [&](const char* name) { return model.link_index(name); };
  // A link and its capsule sibling are fixed to each other.
  EXPECT_EQ(find_entry(acm, l("panda_link3"), l("panda_link3_sc"))->reason, "Adjacent");
  // Neighbours through one joint (fixed siblings included) are adjacent, links two joints
  // apart are not.
  EXPECT_TRUE(is_disabled(acm, l("panda_link3_sc"), l("panda_link4")));
  EXPECT_FALSE(is_disabled(acm, l("panda_link3"), l("panda_link5")));
  apply_srdf(acm, srdf, model);
  // disable_default_collisions + enable_collisions: only the re-enabled capsule pairs stay.
  EXPECT_FALSE(is_disabled(acm, l("panda_link0_sc"), l("panda_link7_sc")));
  EXPECT_TRUE(is_disabled(acm, l("panda_link0_sc"), l("panda_link3_sc")));
  EXPECT_TRUE(is_disabled(acm, l("panda_link4_sc"), l("panda_link0")));
}

TEST(AllowedCollisionMatrix, SrdfWithUnknownLinkIsRejected) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel model = io::load_urdf(test::shared_robot("ur5/ur5.urdf")).model;
  const std::string xml = R"(<robot name="ur5">
  <disable_collisions link1="shoulder_link" link2="elbow_link" reason="Never"/>
</robot>)";
  EXPECT_THAT([&] { (void)io::parse_srdf(xml, "bad.srdf", model); },
              ThrowsMessage<Error>(AllOf(HasSubstr("bad.srdf"), HasSubstr("'elbow_link'"))));
  // A semantic model naming a link the robot lacks (made in code) is rejected as well.
  SemanticModel srdf;
  srdf.source = "made.srdf";
  srdf.disabled_collisions.push_back({"shoulder_link", "nowhere", "Never"});
  AllowedCollisionMatrix acm{model.links().size(), {}};
  EXPECT_THAT([&] { apply_srdf(acm, srdf, model); },
              ThrowsMessage<Error>(AllOf(HasSubstr("made.srdf"), HasSubstr("'nowhere'"))));
}

}  // namespace
}  // namespace reuleaux
