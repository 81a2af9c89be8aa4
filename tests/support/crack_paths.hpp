#pragma once
// The crack path of a coupled run, from the crack snapshots in its result file
// (fields/walls/NNNNNN/xy): shared by the tests that decide a scene from its path.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/h5_reader.hpp"

namespace hydrofrac::testing {

// Positions of the crack's wall nodes in the last snapshot, as (x, y) pairs.
inline std::vector<double> last_crack_nodes(const H5Reader& h5) {
  std::string last;
  for (int n = 0;; ++n) {
    std::string group = std::to_string(n);
    group = "fields/walls/" + std::string(6 - group.size(), '0') + group;
    if (!h5.exists(group)) break;
    last = group;
  }
  EXPECT_FALSE(last.empty());
  return last.empty() ? std::vector<double>{} : h5.column(last + "/xy");
}

// Nodes inside the box |x| in [x_lo, x_hi], |y| in [y_lo, y_hi], on the side `sign` of x.
inline int count_nodes(const std::vector<double>& xy, double sign, double x_lo, double x_hi, double y_lo, double y_hi) {
  int n = 0;
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    const double x = sign * xy[i], y = std::abs(xy[i + 1]);
    n += x >= x_lo && x <= x_hi && y >= y_lo && y <= y_hi;
  }
  return n;
}

// configs/discontinuity_weak*.toml's outcome (paper 5.2), whichever fluid drives the crack:
// the discontinuities at x = +-0.08 m, |y| <= 0.06 m (2.5 mm elements) capture it — on both
// sides it runs along the discontinuity to within two elements of its end (wall nodes at
// 0.055 <= |y| <= 0.065) and no wall node lies on the axis beyond it — and they open over their
// length: 2 x 0.12 m less two elements at each of the four ends.
inline void expect_capture_by_both_weak_discontinuities(const H5Reader& h5) {
  const auto xy = last_crack_nodes(h5);
  for (double side : {1.0, -1.0}) {
    EXPECT_GT(count_nodes(xy, side, 0.07, 0.09, 0.055, 0.065), 0) << "along the discontinuity, side " << side;
    EXPECT_EQ(count_nodes(xy, side, 0.09, 1.0, 0.0, 0.015), 0) << "beyond it on the axis, side " << side;
  }
  EXPECT_GT(h5.column("history/solid/crack_by_law_m/discontinuity").back(), 0.24 - 4 * 2 * 0.0025);
}

// configs/discontinuity_strong*.toml's outcome (paper 5.2, case 2): the crack crosses on both
// sides — wall nodes on the axis at least two elements (2 x 2.5 mm) beyond the discontinuity —
// and does not turn into it: no crack node on it beyond |y| = 0.02 m. Crossing may open
// discontinuity facets next to the crossing point only, inside that band: at most 2 sides x
// 2 x 0.02 m = 0.08 m of them.
inline void expect_crossing_of_both_strong_discontinuities(const H5Reader& h5) {
  const double h = 0.0025;
  const auto xs = last_crack_nodes(h5);
  for (double side : {1.0, -1.0}) {
    EXPECT_GT(count_nodes(xs, side, 0.08 + 2 * h, 1.0, 0.0, 0.015), 0) << "the crack crosses, side " << side;
    EXPECT_EQ(count_nodes(xs, side, 0.07, 0.09, 0.02, 1.0), 0) << "it does not turn into it, side " << side;
  }
  EXPECT_LE(h5.column("history/solid/crack_by_law_m/discontinuity").back(), 2 * 2 * 0.02) << "opened only at the crossing";
}

}  // namespace hydrofrac::testing
