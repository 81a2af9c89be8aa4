#pragma once
// Plain C++ mirror of messages/schema/*.fbs. The transport, the coupler and the solvers use
// these types; only codec.cpp includes the generated FlatBuffers headers.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace hydrofrac::protocol {

inline constexpr std::uint16_t kProtocolVersion = 1;

enum class Role : std::uint8_t { Solid = 0, Fluid = 1 };
std::string_view to_string(Role role);

// --- interface data (interface.fbs) -------------------------------------------------------

struct WallNode {
  std::uint32_t id = 0;
  double x = 0, y = 0;    // m
  double vx = 0, vy = 0;  // m/s
};

// Fluid on the left of n1 -> n2; the normal (dy, -dx)/len points into the solid.
struct WallSegment {
  std::uint32_t n1 = 0, n2 = 0;
  std::uint32_t element = 0;
  std::uint8_t side = 0;
};

struct Point {
  double x = 0, y = 0;
};

struct WallMesh {
  std::uint64_t topology_version = 0;
  std::vector<WallNode> nodes;
  std::vector<WallSegment> segments;
  std::vector<Point> injection_points;
};

struct SegmentLoad {
  double pressure_pa = 0;
  double shear_pa = 0;
  bool wetted = false;
};

struct NodalForce {
  std::uint32_t id = 0;
  double fx = 0, fy = 0;  // N per metre of thickness
};

struct WallLoads {
  std::uint64_t topology_version = 0;
  std::vector<SegmentLoad> segments;
  std::vector<NodalForce> nodal_forces;
};

struct Scalar {
  std::string name;
  double value = 0;
};

struct Diagnostics {
  double residual = -1;  // negative: not applicable
  bool converged = true;
  std::uint32_t substeps = 0;
  double wall_seconds = 0;
  std::vector<Scalar> scalars;
};

struct InterfaceData {
  std::optional<WallMesh> wall_mesh;
  std::optional<WallLoads> wall_loads;
};

// --- lifecycle messages (protocol.fbs) ----------------------------------------------------

struct Hello {
  Role role = Role::Solid;
  std::string name;
  std::vector<std::string> capabilities;
  std::int64_t pid = 0;
  std::string host;
  bool heartbeat_channel = false;
};

struct Configure {
  std::string scene;  // TOML text of the participant's section
  double start_time_s = 0;
  double dt_s = 0;
  std::uint32_t substeps = 1;
  std::uint32_t coupling_window = 1;
  double heartbeat_interval_s = 0.5;
  double peer_timeout_s = 5;
  std::string fields_path{};  // field snapshots go here (HDF5); empty: none
};

struct Advance {
  std::uint64_t step = 0;
  double t_start_s = 0;
  double dt_s = 0;
  std::uint32_t n_steps = 1;
  std::uint32_t substeps = 1;
  bool until_converged = false;
  std::uint32_t max_substeps = 0;
  double tolerance = 0;
  InterfaceData input;
  bool write_fields = false;  // a field snapshot at the end of this window
  bool repeatable = false;    // an implicit scheme may Restore and repeat it (protocol.fbs)
};

struct AdvanceResult {
  std::uint64_t step = 0;
  double t_end_s = 0;
  InterfaceData output;
  Diagnostics diagnostics;
};

// Empty path: in memory under id (implicit schemes). A path: to / from that restart file on
// the participant's machine (run.restart_interval_s; docs/reliability.md).
struct Checkpoint {
  std::uint32_t id = 0;
  std::string path;
};
struct Restore {
  std::uint32_t id = 0;
  std::string path;
};
struct Finalize {
  std::string reason;
};
struct Ack {
  InterfaceData output;
  Diagnostics diagnostics;
};
struct Error {
  std::string message;
  std::uint64_t step = 0;
};
struct Heartbeat {
  std::string name;
};

using Body = std::variant<Hello, Configure, Advance, AdvanceResult, Checkpoint, Restore, Finalize,
                          Ack, Error, Heartbeat>;

struct Message {
  std::uint64_t seq = 0;
  Body body;
};

// "Hello", "Advance", ...: for error messages and logs.
std::string_view body_name(std::size_t index);
inline std::string_view body_name(const Body& body) { return body_name(body.index()); }

// Position of message type T in Body, at compile time.
template <class T, class V = Body>
struct BodyIndex;
template <class T, class... Ts>
struct BodyIndex<T, std::variant<Ts...>> {
  static constexpr std::size_t value = [] {
    std::size_t i = 0;
    (void)((std::is_same_v<T, Ts> ? false : (++i, true)) && ...);
    return i;
  }();
  static_assert(value < sizeof...(Ts), "not a protocol message type");
};
template <class T>
std::string_view body_name() { return body_name(BodyIndex<T>::value); }

}  // namespace hydrofrac::protocol
