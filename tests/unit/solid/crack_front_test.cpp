// The insertion check's candidates (crack_front.hpp): every facet at a crack node, or only
// those at its front — tips, kinks and junctions — and never those that leave the nodes inside
// a straight stretch.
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

}  // namespace
}  // namespace hydrofrac::solid
