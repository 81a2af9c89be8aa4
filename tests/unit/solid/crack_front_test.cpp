// The insertion check's candidates (crack_front.hpp): every facet at a crack node, or only
// those at its front — tips, kinks and junctions — and never those that leave the nodes inside
// a straight stretch; with a tip kink limit, no facet of the tip's own law turning further.
#include "hydrofrac/solid/crack_front.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

constexpr int kRow = 11;  // nodes per row of the 10 x 10 square: node (i, j) is j * 11 + i

// A 1 m square of 0.1 m cells with a crack along y = 0 from node i = 2 to i = 9.
struct Cracked {
  std::unique_ptr<SolidModel> model;
  std::vector<int> crack;
  void cut(int a, int b) {
    const int f = model->topology().find_facet(a, b);
    if (f < 0) throw std::logic_error("no facet between the nodes");
    crack.push_back(model->insert_open_crack(f));
  }
};

Cracked straight_crack() {
  Cracked c{testing::make_model(structured_rectangle(-0.5, -0.5, 1.0, 1.0, 10, 10)), {}};
  for (int i = 2; i < 9; ++i) c.cut(5 * kRow + i, 5 * kRow + i + 1);
  return c;
}

bool touches(const SolidModel& m, int facet, int node) {
  const auto& o = m.topology().facets()[facet].origin_nodes;
  return o[0] == node || o[1] == node;
}

TEST(CrackFront, AStraightCracksFrontIsTheFacetsAtItsTwoTips) {
  Cracked c = straight_crack();
  const SolidModel& m = *c.model;
  const std::vector<int> all = crack_candidate_facets(m, c.crack, CrackFacets::Connected);
  const std::vector<int> front = crack_candidate_facets(m, c.crack, CrackFacets::Front);
  const int tips[2] = {5 * kRow + 2, 5 * kRow + 9};
  const std::set<int> all_set(all.begin(), all.end());
  for (int f : front) {
    EXPECT_TRUE(all_set.count(f)) << "facet " << f << " is not at the crack";
    EXPECT_TRUE(touches(m, f, tips[0]) || touches(m, f, tips[1])) << "facet " << f << " is off the tips";
  }
  for (int f : all)
    if (touches(m, f, tips[0]) || touches(m, f, tips[1]))
      EXPECT_TRUE(std::count(front.begin(), front.end(), f)) << "tip facet " << f << " left out";
  // The facets leaving the six nodes inside the stretch (4 a node: up, down and two diagonals,
  // besides the crack's own) are the connected set's and not the front's.
  EXPECT_GT(all.size(), front.size() + 6 * 4);
}

TEST(CrackFront, AKinkAndAJunctionAreOnTheFront) {
  Cracked c = straight_crack();
  c.cut(5 * kRow + 9, 6 * kRow + 9);  // a 90 degree turn at the right end
  c.cut(5 * kRow + 5, 4 * kRow + 5);  // a branch down from inside the stretch
  const SolidModel& m = *c.model;
  const std::vector<int> front = crack_candidate_facets(m, c.crack, CrackFacets::Front);
  auto on_front = [&](int node) {
    return std::any_of(front.begin(), front.end(), [&](int f) { return touches(m, f, node); });
  };
  EXPECT_TRUE(on_front(5 * kRow + 9)) << "the kink";
  EXPECT_TRUE(on_front(6 * kRow + 9)) << "the turned tip";
  EXPECT_TRUE(on_front(5 * kRow + 5)) << "the junction";
  EXPECT_TRUE(on_front(4 * kRow + 5)) << "the branch's tip";
  // A node inside a straight stretch ((3, 5): between the left tip and (4, 5), itself inside):
  // only through the facet it shares with the tip.
  for (int f : front)
    if (touches(m, f, 5 * kRow + 3)) EXPECT_TRUE(touches(m, f, 5 * kRow + 2)) << "facet " << f;
}

// The straight crack of straight_crack(), the facet from the right tip straight up given a law
// of its own (a discontinuity there).
Cracked straight_crack_with_a_discontinuity_above_its_tip() {
  Mesh mesh = structured_rectangle(-0.5, -0.5, 1.0, 1.0, 10, 10);
  Topology probe(mesh);
  std::vector<int> laws(probe.facet_count(), 0);
  laws[probe.find_facet(5 * kRow + 9, 6 * kRow + 9)] = 1;
  FractureProperties weak = testing::strong();
  weak.sigma_max_pa /= 2;
  Cracked c{std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{testing::rock()},
                                         std::vector<FractureProperties>{testing::strong(), weak}, laws, SolidSettings{}),
            {}};
  for (int i = 2; i < 9; ++i) c.cut(5 * kRow + i, 5 * kRow + i + 1);
  return c;
}

TEST(CrackFront, ATipTurnsIntoItsOwnLawsFacetsByAtMostTheKinkLimitAndOntoAnotherLawsAtAnyAngle) {
  Cracked c = straight_crack_with_a_discontinuity_above_its_tip();
  const SolidModel& m = *c.model;
  const int tip = 5 * kRow + 9;
  auto has = [&](const std::vector<int>& list, int a, int b) {
    return std::count(list.begin(), list.end(), m.topology().find_facet(a, b)) == 1;
  };
  const std::vector<int> free = crack_candidate_facets(m, c.crack, CrackFacets::Front);
  const std::vector<int> limited = crack_candidate_facets(m, c.crack, CrackFacets::Front, 60.0);
  // Without a limit every facet at the tip; with 60 degrees: ahead (0 degrees) yes, straight
  // down into the rock (90) no, straight up onto the discontinuity (90, another law) yes.
  EXPECT_TRUE(has(free, tip, tip + 1) && has(free, tip, tip - kRow) && has(free, tip, tip + kRow));
  EXPECT_TRUE(has(limited, tip, tip + 1)) << "the continuation";
  EXPECT_FALSE(has(limited, tip, tip - kRow)) << "a 90 degree turn into the rock";
  EXPECT_TRUE(has(limited, tip, tip + kRow)) << "onto the discontinuity";
  // Every facet the limit keeps at this tip turns by at most 60 degrees or is the discontinuity's.
  const auto& nodes = m.mesh().nodes;
  for (int f : limited) {
    const auto& o = m.topology().facets()[f].origin_nodes;
    if (o[0] != tip && o[1] != tip) continue;
    const int other = o[0] == tip ? o[1] : o[0];
    const double turn = std::acos((nodes[other] - nodes[tip]).normalized().dot(Vec2(1, 0))) * 180 / M_PI;
    EXPECT_TRUE(turn <= 60 + 1e-9 || m.facet_properties(f) == 1) << "facet to node " << other << " turns " << turn;
  }
  EXPECT_LT(limited.size(), free.size());
}

}  // namespace
}  // namespace hydrofrac::solid
