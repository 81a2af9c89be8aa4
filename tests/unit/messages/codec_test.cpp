// Round trips of every protocol message through encode/decode, and rejection of damaged
// buffers: a truncated, corrupted or foreign buffer raises ProtocolError and is never read.
#include "hydrofrac/messages/codec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::protocol {
namespace {

InterfaceData sample_walls() {
  InterfaceData d;
  WallMesh& m = d.wall_mesh.emplace();
  m.topology_version = 7;
  m.nodes = {{3, 0.1, 0.2, 0.3, 0.4}, {9, -1.5, 2.5, -3.5, 4.5}};
  m.segments = {{3, 9, 12, 1}, {9, 3, kNoElement, 0}};
  m.injection_points = {{0.5, -0.25}, {-0.125, 0.75}};
  return d;
}

InterfaceData sample_loads() {
  InterfaceData d;
  WallLoads& l = d.wall_loads.emplace();
  l.topology_version = 7;
  l.segments = {{1.5e6, -2.0e3, true}, {0.0, 0.0, false}};
  l.nodal_forces = {{3, 10.0, -20.0}, {9, -0.5, 0.25}};
  return d;
}

Diagnostics sample_diagnostics() { return {1e-4, false, 42, 0.125, {{"pressure_pa", 3.5e5}, {"volume_m2", 1e-6}}}; }

template <class T>
T round_trip(const T& body, std::uint64_t seq = 17) {
  const Message out = decode(encode(Message{seq, body}));
  EXPECT_EQ(out.seq, seq);
  EXPECT_TRUE(std::holds_alternative<T>(out.body)) << "got " << body_name(out.body);
  return std::get<T>(out.body);
}

void expect_same(const InterfaceData& a, const InterfaceData& b) {
  ASSERT_EQ(a.wall_mesh.has_value(), b.wall_mesh.has_value());
  ASSERT_EQ(a.wall_loads.has_value(), b.wall_loads.has_value());
  if (a.wall_mesh) {
    EXPECT_EQ(a.wall_mesh->topology_version, b.wall_mesh->topology_version);
    ASSERT_EQ(a.wall_mesh->nodes.size(), b.wall_mesh->nodes.size());
    for (std::size_t i = 0; i < a.wall_mesh->nodes.size(); ++i) {
      const auto &x = a.wall_mesh->nodes[i], &y = b.wall_mesh->nodes[i];
      EXPECT_EQ(x.id, y.id);
      EXPECT_EQ(x.x, y.x);
      EXPECT_EQ(x.y, y.y);
      EXPECT_EQ(x.vx, y.vx);
      EXPECT_EQ(x.vy, y.vy);
    }
    ASSERT_EQ(a.wall_mesh->segments.size(), b.wall_mesh->segments.size());
    for (std::size_t i = 0; i < a.wall_mesh->segments.size(); ++i) {
      const auto &x = a.wall_mesh->segments[i], &y = b.wall_mesh->segments[i];
      EXPECT_EQ(x.n1, y.n1);
      EXPECT_EQ(x.n2, y.n2);
      EXPECT_EQ(x.element, y.element);
      EXPECT_EQ(x.side, y.side);
    }
    ASSERT_EQ(a.wall_mesh->injection_points.size(), b.wall_mesh->injection_points.size());
    for (std::size_t i = 0; i < a.wall_mesh->injection_points.size(); ++i) {
      EXPECT_EQ(a.wall_mesh->injection_points[i].x, b.wall_mesh->injection_points[i].x);
      EXPECT_EQ(a.wall_mesh->injection_points[i].y, b.wall_mesh->injection_points[i].y);
    }
  }
  if (a.wall_loads) {
    EXPECT_EQ(a.wall_loads->topology_version, b.wall_loads->topology_version);
    ASSERT_EQ(a.wall_loads->segments.size(), b.wall_loads->segments.size());
    for (std::size_t i = 0; i < a.wall_loads->segments.size(); ++i) {
      EXPECT_EQ(a.wall_loads->segments[i].pressure_pa, b.wall_loads->segments[i].pressure_pa);
      EXPECT_EQ(a.wall_loads->segments[i].shear_pa, b.wall_loads->segments[i].shear_pa);
      EXPECT_EQ(a.wall_loads->segments[i].wetted, b.wall_loads->segments[i].wetted);
    }
    ASSERT_EQ(a.wall_loads->nodal_forces.size(), b.wall_loads->nodal_forces.size());
    for (std::size_t i = 0; i < a.wall_loads->nodal_forces.size(); ++i) {
      EXPECT_EQ(a.wall_loads->nodal_forces[i].id, b.wall_loads->nodal_forces[i].id);
      EXPECT_EQ(a.wall_loads->nodal_forces[i].fx, b.wall_loads->nodal_forces[i].fx);
      EXPECT_EQ(a.wall_loads->nodal_forces[i].fy, b.wall_loads->nodal_forces[i].fy);
    }
  }
}

void expect_same(const Diagnostics& a, const Diagnostics& b) {
  EXPECT_EQ(a.residual, b.residual);
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_EQ(a.substeps, b.substeps);
  EXPECT_EQ(a.wall_seconds, b.wall_seconds);
  ASSERT_EQ(a.scalars.size(), b.scalars.size());
  for (std::size_t i = 0; i < a.scalars.size(); ++i) {
    EXPECT_EQ(a.scalars[i].name, b.scalars[i].name);
    EXPECT_EQ(a.scalars[i].value, b.scalars[i].value);
  }
}

TEST(Codec, HelloRoundTrips) {
  const Hello in{Role::Fluid, "lb-fluid", {"checkpoint", "until-converged"}, 4242, "node7", true};
  const Hello out = round_trip(in);
  EXPECT_EQ(out.role, Role::Fluid);
  EXPECT_EQ(out.name, in.name);
  EXPECT_EQ(out.capabilities, in.capabilities);
  EXPECT_EQ(out.pid, 4242);
  EXPECT_EQ(out.host, "node7");
  EXPECT_TRUE(out.heartbeat_channel);
}

TEST(Codec, ConfigureRoundTrips) {
  const Configure in{"a = 1\n[b]\nc = \"x\"\n", 0.5, 1.5e-6, 12, 3, 0.25, 4.0};
  const Configure out = round_trip(in);
  EXPECT_EQ(out.scene, in.scene);
  EXPECT_EQ(out.start_time_s, 0.5);
  EXPECT_EQ(out.dt_s, 1.5e-6);
  EXPECT_EQ(out.substeps, 12u);
  EXPECT_EQ(out.coupling_window, 3u);
  EXPECT_EQ(out.heartbeat_interval_s, 0.25);
  EXPECT_EQ(out.peer_timeout_s, 4.0);
}

TEST(Codec, AdvanceRoundTripsWithWallMesh) {
  const Advance in{99, 1.25, 1e-3, 4, 16, true, 1000, 1e-5, sample_walls()};
  const Advance out = round_trip(in);
  EXPECT_EQ(out.step, 99u);
  EXPECT_EQ(out.t_start_s, 1.25);
  EXPECT_EQ(out.dt_s, 1e-3);
  EXPECT_EQ(out.n_steps, 4u);
  EXPECT_EQ(out.substeps, 16u);
  EXPECT_TRUE(out.until_converged);
  EXPECT_EQ(out.max_substeps, 1000u);
  EXPECT_EQ(out.tolerance, 1e-5);
  expect_same(in.input, out.input);
}

TEST(Codec, AdvanceResultRoundTripsWithLoadsAndDiagnostics) {
  const AdvanceResult in{99, 1.254, sample_loads(), sample_diagnostics()};
  const AdvanceResult out = round_trip(in);
  EXPECT_EQ(out.step, 99u);
  EXPECT_EQ(out.t_end_s, 1.254);
  expect_same(in.output, out.output);
  expect_same(in.diagnostics, out.diagnostics);
}

TEST(Codec, AckRoundTripsWithBothInterfaceParts) {
  Ack in{sample_walls(), sample_diagnostics()};
  in.output.wall_loads = sample_loads().wall_loads;
  const Ack out = round_trip(in);
  expect_same(in.output, out.output);
  expect_same(in.diagnostics, out.diagnostics);
}

TEST(Codec, SmallMessagesRoundTrip) {
  EXPECT_EQ(round_trip(Checkpoint{5, {}}).id, 5u);
  EXPECT_EQ(round_trip(Restore{6, {}}).id, 6u);
  EXPECT_EQ(round_trip(Checkpoint{0, "/data/run.restart/solid.40.state"}).path, "/data/run.restart/solid.40.state");
  EXPECT_EQ(round_trip(Restore{0, "/data/run.restart/fluid.40.state"}).path, "/data/run.restart/fluid.40.state");
  EXPECT_EQ(round_trip(Checkpoint{5, {}}).path, "");
  EXPECT_EQ(round_trip(Finalize{"done"}).reason, "done");
  const Error e = round_trip(Error{"solid diverged", 12});
  EXPECT_EQ(e.message, "solid diverged");
  EXPECT_EQ(e.step, 12u);
  EXPECT_EQ(round_trip(Heartbeat{"fluid"}).name, "fluid");
}

TEST(Codec, DecodesFromAnUnalignedBuffer) {
  // ZeroMQ hands small frames at any address; decoding must not depend on it.
  const auto bytes = encode(Message{9, Advance{3, 0, 1e-3, 1, 1, false, 0, 0, sample_walls()}});
  std::vector<std::uint8_t> shifted(bytes.size() + 3);
  std::copy(bytes.begin(), bytes.end(), shifted.begin() + 3);
  const Message m = decode(std::span(shifted.data() + 3, bytes.size()));
  EXPECT_EQ(m.seq, 9u);
  expect_same(std::get<Advance>(m.body).input, sample_walls());
}

TEST(Codec, RejectsEveryTruncation) {
  const auto bytes = encode(Message{1, Advance{1, 0, 1e-3, 1, 1, false, 0, 0, sample_walls()}});
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(decode(std::span(bytes.data(), n)), ProtocolError) << "truncated to " << n << " bytes";
  }
}

TEST(Codec, RejectsAForeignBufferByIdentifier) {
  auto bytes = encode(Message{1, Heartbeat{"x"}});
  bytes[8] = 'X';  // after the 4-byte size prefix, the identifier lives at bytes 8..11
  try {
    decode(bytes);
    FAIL() << "a buffer without the HFRC identifier was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("HFRC"), std::string::npos) << e.what();
  }
}

TEST(Codec, RejectsARootOffsetOutsideTheBuffer) {
  auto bytes = encode(Message{1, Heartbeat{"x"}});
  bytes[4] = 0xff;  // the root offset follows the size prefix
  bytes[5] = 0xff;
  try {
    decode(bytes);
    FAIL() << "a buffer with a wild root offset was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("verification"), std::string::npos) << e.what();
  }
}

TEST(Codec, RandomCorruptionIsRejectedOrDecodedButNeverReadOutOfBounds) {
  // Run under the sanitizer preset this proves no out-of-bounds read; in any build it proves
  // no crash, and that a good share of corruptions are caught by the verifier.
  const auto clean = encode(Message{1, AdvanceResult{3, 1.0, sample_loads(), sample_diagnostics()}});
  std::mt19937 rng(1234);
  int rejected = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    auto bytes = clean;
    for (int k = 0; k < 4; ++k) bytes[rng() % bytes.size()] = static_cast<std::uint8_t>(rng());
    try {
      (void)decode(bytes);
    } catch (const ProtocolError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, trials / 10);
}

}  // namespace
}  // namespace hydrofrac::protocol

// Inputs the fuzzers found (tests/fuzz/regressions/<harness>/, scripts/fuzz.sh): each must be
// refused with a ProtocolError or decode to a message whose bools hold a valid value (reading
// a bool byte of 17 is undefined: the first finding, an AdvanceResult whose segment load had
// wetted = 17). Under the sanitize preset the same inputs run with ASan and UBSan.
namespace hydrofrac::protocol {
namespace {

std::vector<std::filesystem::path> regression_inputs(const std::string& harness) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HYDROFRAC_SOURCE_DIR) + "/tests/fuzz/regressions/" + harness))
    out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool canonical(bool b) {
  unsigned char raw;
  std::memcpy(&raw, &b, 1);
  return raw <= 1;
}

TEST(Codec, FuzzerFindingsDecodeSafely) {
  const auto inputs = regression_inputs("decode");
  ASSERT_FALSE(inputs.empty());
  for (const auto& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<std::uint8_t> bytes(raw.begin(), raw.end());
    try {
      const Message m = decode(bytes);
      auto check = [&](const InterfaceData& d) {
        if (d.wall_loads)
          for (const SegmentLoad& s : d.wall_loads->segments) EXPECT_TRUE(canonical(s.wetted)) << path;
      };
      if (const auto* r = std::get_if<AdvanceResult>(&m.body)) check(r->output);
      if (const auto* a = std::get_if<Advance>(&m.body)) check(a->input);
      if (const auto* k = std::get_if<Ack>(&m.body)) check(k->output);
      Encoder e;
      (void)e.encode(m);
    } catch (const ProtocolError&) {
    }
  }
}

}  // namespace
}  // namespace hydrofrac::protocol
