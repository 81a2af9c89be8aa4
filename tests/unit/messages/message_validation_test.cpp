// Semantic validation of decoded messages (message_validation.hpp): one test per rule, each
// breaking one field of an otherwise valid message, encoding it and decoding it; the error
// names the message, the field and the value. And the topology order the coupler keeps.
#include "hydrofrac/messages/message_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "hydrofrac/coupler/topology_order.hpp"
#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

WallMesh triangle_walls() {
  WallMesh m;
  m.topology_version = 3;
  m.nodes = {{1, 0, 0, 0, 0}, {2, 1, 0, 0, 0}, {3, 0, 1, 0, 0}};
  m.segments = {{1, 2, 0, 0}, {2, 3, 0, 1}, {3, 1, 1, 0}};
  m.injection_points = {{0.2, 0.2}};
  return m;
}

Advance valid_advance() {
  Advance a;
  a.dt_s = 1e-3;
  a.n_steps = 4;
  a.substeps = 2;
  a.tolerance = 1e-3;
  a.input.wall_mesh = triangle_walls();
  WallLoads l;
  l.segments = {{1e5, 0, true}, {1e5, 0, true}, {1e5, 0, true}};
  l.nodal_forces = {{1, 1, 2}, {2, 3, 4}, {3, 5, 6}};
  a.input.wall_loads = l;
  return a;
}

// Encodes `m`, decodes it, and returns the ProtocolError's text ("" if it decoded).
std::string error_of(const Message& m) {
  Encoder e;
  const auto bytes = e.encode(m);
  try {
    decode(bytes);
  } catch (const ProtocolError& err) {
    return err.what();
  }
  return "";
}

std::string advance_error(const std::function<void(Advance&)>& edit) {
  Advance a = valid_advance();
  edit(a);
  return error_of({1, a});
}

TEST(MessageValidation, AValidMessageDecodes) { EXPECT_EQ(error_of({1, valid_advance()}), ""); }

TEST(MessageValidation, NodePositionsAndVelocitiesMustBeFinite) {
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->nodes[1].x = kNaN; })
                .find("received Advance with input.wall_mesh.nodes[1].x = nan: must be finite"),
            std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->nodes[2].vy = kInf; })
                .find("input.wall_mesh.nodes[2].vy = inf"),
            std::string::npos);
}

TEST(MessageValidation, NodeIdsMustBeUnique) {
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->nodes[2].id = 1; })
                .find("input.wall_mesh.nodes[2].id = 1: the id repeats an earlier node's"),
            std::string::npos);
}

TEST(MessageValidation, SegmentsMustNameNodesOfTheMesh) {
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->segments[1].n2 = 99; })
                .find("input.wall_mesh.segments[1].n2 = 99: names no node of the wall mesh"),
            std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->segments[0].n2 = 1; })
                .find("input.wall_mesh.segments[0].n2 = 1: equals n1"),
            std::string::npos);
}

TEST(MessageValidation, InjectionPointsMustBeFinite) {
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_mesh->injection_points[0].y = kNaN; })
                .find("input.wall_mesh.injection_points[0].y = nan"),
            std::string::npos);
}

TEST(MessageValidation, LoadsMustBeFinite) {
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_loads->segments[2].pressure_pa = kNaN; })
                .find("input.wall_loads.segments[2].pressure_pa = nan"),
            std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_loads->segments[0].shear_pa = -kInf; })
                .find("input.wall_loads.segments[0].shear_pa = -inf"),
            std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.input.wall_loads->nodal_forces[1].fy = kNaN; })
                .find("input.wall_loads.nodal_forces[1].fy = nan"),
            std::string::npos);
}

TEST(MessageValidation, AdvanceNeedsAPositiveStepAndCounts) {
  EXPECT_NE(advance_error([](Advance& a) { a.dt_s = 0; }).find("received Advance with dt_s = 0: must be a finite step > 0"),
            std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.dt_s = kInf; }).find("dt_s = inf"), std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.t_start_s = kNaN; }).find("t_start_s = nan"), std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.n_steps = 0; }).find("n_steps = 0: must be at least 1"), std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.substeps = 0; }).find("substeps = 0"), std::string::npos);
  EXPECT_NE(advance_error([](Advance& a) { a.tolerance = -1; }).find("tolerance = -1"), std::string::npos);
}

TEST(MessageValidation, ResultsAndConfigureAreChecked) {
  AdvanceResult r;
  r.t_end_s = kNaN;
  EXPECT_NE(error_of({1, r}).find("received AdvanceResult with t_end_s = nan"), std::string::npos);
  r.t_end_s = 1;
  r.output.wall_mesh = triangle_walls();
  r.output.wall_mesh->nodes[0].y = kNaN;
  EXPECT_NE(error_of({1, r}).find("output.wall_mesh.nodes[0].y = nan"), std::string::npos);
  Ack ack;
  ack.output.wall_mesh = triangle_walls();
  ack.output.wall_mesh->segments[2].n1 = 7;
  EXPECT_NE(error_of({1, ack}).find("received Ack with output.wall_mesh.segments[2].n1 = 7"), std::string::npos);
  Configure c{"", 0, -1e-3, 1, 1, 0.1, 1};
  EXPECT_NE(error_of({1, c}).find("received Configure with dt_s = -0.001"), std::string::npos);
  c.dt_s = 0;  // "auto": allowed
  EXPECT_EQ(error_of({1, c}), "");
  c.peer_timeout_s = 0;
  EXPECT_NE(error_of({1, c}).find("peer_timeout_s = 0"), std::string::npos);
}

TEST(MessageValidation, DiagnosticsMayCarryABlowUpsNan) {
  // The convergence monitor names a non-finite residual or scalar with its step; the codec
  // must let it through to be named.
  AdvanceResult r;
  r.t_end_s = 1;
  r.diagnostics.residual = kNaN;
  r.diagnostics.scalars = {{"pressure_pa", kNaN}};
  EXPECT_EQ(error_of({1, r}), "");
}

TEST(TopologyOrder, AVersionThatDecreasesIsRefusedExceptAfterARestore) {
  coupler::TopologyOrder order;
  AdvanceResult r;
  r.output.wall_mesh = triangle_walls();
  r.output.wall_mesh->topology_version = 4;
  order.check(r, "solid", 10);
  order.checkpoint(1);
  r.output.wall_mesh->topology_version = 6;
  order.check(r, "solid", 11);
  r.output.wall_mesh->topology_version = 5;
  try {
    order.check(r, "solid", 12);
    FAIL() << "a decreasing version passed";
  } catch (const PeerError& e) {
    EXPECT_NE(std::string(e.what()).find("topology_version = 5, below its last one (6)"), std::string::npos) << e.what();
  }
  order.restore(1);  // back to 4: a repeated window may publish 4 or 5 again
  r.output.wall_mesh->topology_version = 5;
  EXPECT_NO_THROW(order.check(r, "solid", 11));
}

}  // namespace
}  // namespace hydrofrac::protocol
