#pragma once
// Bit-for-bit comparison of what a participant answered (Checkpoint/Restore tests): every
// number of the interface data and the diagnostics, compared as bit patterns, so that a
// difference in the last bit (or a NaN) shows.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::testing {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline ::testing::AssertionResult bitwise_equal(const protocol::AdvanceResult& a, const protocol::AdvanceResult& b) {
  auto fail = [](const std::string& what) { return ::testing::AssertionFailure() << what; };
  if (a.output.wall_mesh.has_value() != b.output.wall_mesh.has_value()) return fail("wall mesh present in one only");
  if (a.output.wall_mesh) {
    const auto &m = *a.output.wall_mesh, &n = *b.output.wall_mesh;
    if (m.topology_version != n.topology_version) return fail("topology_version");
    if (m.nodes.size() != n.nodes.size() || m.segments.size() != n.segments.size()) return fail("wall mesh sizes");
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const auto &p = m.nodes[i], &q = n.nodes[i];
      if (p.id != q.id || !same_bits(p.x, q.x) || !same_bits(p.y, q.y) || !same_bits(p.vx, q.vx) || !same_bits(p.vy, q.vy))
        return fail("wall node " + std::to_string(i));
    }
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
      const auto &p = m.segments[i], &q = n.segments[i];
      if (p.n1 != q.n1 || p.n2 != q.n2 || p.element != q.element || p.side != q.side)
        return fail("wall segment " + std::to_string(i));
    }
  }
  if (a.output.wall_loads.has_value() != b.output.wall_loads.has_value()) return fail("wall loads present in one only");
  if (a.output.wall_loads) {
    const auto &l = *a.output.wall_loads, &k = *b.output.wall_loads;
    if (l.segments.size() != k.segments.size() || l.nodal_forces.size() != k.nodal_forces.size()) return fail("load sizes");
    for (std::size_t i = 0; i < l.segments.size(); ++i)
      if (!same_bits(l.segments[i].pressure_pa, k.segments[i].pressure_pa) ||
          !same_bits(l.segments[i].shear_pa, k.segments[i].shear_pa) || l.segments[i].wetted != k.segments[i].wetted)
        return fail("segment load " + std::to_string(i));
    for (std::size_t i = 0; i < l.nodal_forces.size(); ++i)
      if (l.nodal_forces[i].id != k.nodal_forces[i].id || !same_bits(l.nodal_forces[i].fx, k.nodal_forces[i].fx) ||
          !same_bits(l.nodal_forces[i].fy, k.nodal_forces[i].fy))
        return fail("nodal force " + std::to_string(i));
  }
  const auto &d = a.diagnostics, &e = b.diagnostics;
  if (!same_bits(d.residual, e.residual) || d.substeps != e.substeps || d.converged != e.converged)
    return fail("residual, sub-steps or converged");
  if (d.scalars.size() != e.scalars.size()) return fail("scalar count");
  for (std::size_t i = 0; i < d.scalars.size(); ++i)
    if (d.scalars[i].name != e.scalars[i].name || !same_bits(d.scalars[i].value, e.scalars[i].value))
      return fail("scalar " + d.scalars[i].name + ": " + std::to_string(d.scalars[i].value) + " vs " +
                  std::to_string(e.scalars[i].value));
  return ::testing::AssertionSuccess();
}

}  // namespace hydrofrac::testing
