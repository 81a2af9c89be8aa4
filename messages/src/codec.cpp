#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/message_validation.hpp"

#include <flatbuffers/flatbuffers.h>

#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>

#include "hydrofrac/messages/errors.hpp"
#include "protocol_generated.h"

namespace hydrofrac::protocol {
namespace w = hydrofrac::wire;
namespace fb = flatbuffers;

std::string_view to_string(Role role) { return role == Role::Solid ? "solid" : "fluid"; }

std::string_view body_name(std::size_t index) {
  static constexpr std::string_view names[] = {"Hello",   "Configure", "Advance", "AdvanceResult",
                                               "Checkpoint", "Restore", "Finalize", "Ack",
                                               "Error",   "Heartbeat"};
  static_assert(std::size(names) == std::variant_size_v<Body>);
  return index < std::size(names) ? names[index] : std::string_view("unknown");
}

namespace {

// ---------------------------------------------------------------- encode

fb::Offset<w::InterfaceData> put(fb::FlatBufferBuilder& b, const InterfaceData& d) {
  fb::Offset<w::WallMesh> mesh = 0;
  if (d.wall_mesh) {
    const WallMesh& m = *d.wall_mesh;
    w::WallNode* nodes = nullptr;
    auto nodes_off = b.CreateUninitializedVectorOfStructs(m.nodes.size(), &nodes);
    for (const WallNode& n : m.nodes) *nodes++ = w::WallNode(n.id, n.x, n.y, n.vx, n.vy);
    w::WallSegment* segs = nullptr;
    auto segs_off = b.CreateUninitializedVectorOfStructs(m.segments.size(), &segs);
    for (const WallSegment& s : m.segments) *segs++ = w::WallSegment(s.n1, s.n2, s.element, s.side);
    w::Point* pts = nullptr;
    auto pts_off = b.CreateUninitializedVectorOfStructs(m.injection_points.size(), &pts);
    for (const Point& p : m.injection_points) *pts++ = w::Point(p.x, p.y);
    mesh = w::CreateWallMesh(b, m.topology_version, nodes_off, segs_off, pts_off);
  }
  fb::Offset<w::WallLoads> loads = 0;
  if (d.wall_loads) {
    const WallLoads& l = *d.wall_loads;
    w::SegmentLoad* segs = nullptr;
    auto segs_off = b.CreateUninitializedVectorOfStructs(l.segments.size(), &segs);
    for (const SegmentLoad& s : l.segments) *segs++ = w::SegmentLoad(s.pressure_pa, s.shear_pa, s.wetted);
    w::NodalForce* forces = nullptr;
    auto forces_off = b.CreateUninitializedVectorOfStructs(l.nodal_forces.size(), &forces);
    for (const NodalForce& f : l.nodal_forces) *forces++ = w::NodalForce(f.id, f.fx, f.fy);
    loads = w::CreateWallLoads(b, l.topology_version, segs_off, forces_off);
  }
  return w::CreateInterfaceData(b, mesh, loads);
}

fb::Offset<w::Diagnostics> put(fb::FlatBufferBuilder& b, const Diagnostics& d) {
  std::vector<fb::Offset<w::Scalar>> scalars;
  scalars.reserve(d.scalars.size());
  for (const Scalar& s : d.scalars) scalars.push_back(w::CreateScalarDirect(b, s.name.c_str(), s.value));
  return w::CreateDiagnosticsDirect(b, d.residual, d.converged, d.substeps, d.wall_seconds, &scalars);
}

struct BodyWriter {
  fb::FlatBufferBuilder& b;

  std::pair<w::Body, fb::Offset<void>> operator()(const Hello& m) {
    std::vector<fb::Offset<fb::String>> caps;
    for (const auto& c : m.capabilities) caps.push_back(b.CreateString(c));
    auto off = w::CreateHelloDirect(b, static_cast<w::Role>(m.role), m.name.c_str(), &caps, m.pid,
                                    m.host.c_str(), m.heartbeat_channel);
    return {w::Body_Hello, off.Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Configure& m) {
    auto off = w::CreateConfigureDirect(b, m.scene.c_str(), m.start_time_s, m.dt_s, m.substeps,
                                        m.coupling_window, m.heartbeat_interval_s, m.peer_timeout_s,
                                        m.fields_path.empty() ? nullptr : m.fields_path.c_str());
    return {w::Body_Configure, off.Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Advance& m) {
    auto input = put(b, m.input);
    auto off = w::CreateAdvance(b, m.step, m.t_start_s, m.dt_s, m.n_steps, m.substeps,
                                m.until_converged, m.max_substeps, m.tolerance, input, m.write_fields,
                                m.repeatable);
    return {w::Body_Advance, off.Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const AdvanceResult& m) {
    auto output = put(b, m.output);
    auto diag = put(b, m.diagnostics);
    return {w::Body_AdvanceResult, w::CreateAdvanceResult(b, m.step, m.t_end_s, output, diag).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Checkpoint& m) {
    return {w::Body_Checkpoint, w::CreateCheckpoint(b, m.id, m.path.empty() ? fb::Offset<fb::String>() : b.CreateString(m.path)).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Restore& m) {
    return {w::Body_Restore, w::CreateRestore(b, m.id, m.path.empty() ? fb::Offset<fb::String>() : b.CreateString(m.path)).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Finalize& m) {
    return {w::Body_Finalize, w::CreateFinalizeDirect(b, m.reason.c_str()).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Ack& m) {
    auto output = put(b, m.output);
    auto diag = put(b, m.diagnostics);
    return {w::Body_Ack, w::CreateAck(b, output, diag).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Error& m) {
    return {w::Body_Error, w::CreateErrorDirect(b, m.message.c_str(), m.step).Union()};
  }
  std::pair<w::Body, fb::Offset<void>> operator()(const Heartbeat& m) {
    return {w::Body_Heartbeat, w::CreateHeartbeatDirect(b, m.name.c_str()).Union()};
  }
};

// ---------------------------------------------------------------- decode

std::string str(const fb::String* s) { return s ? s->str() : std::string(); }

// The wire structs and the protocol.hpp structs have the same layout (checked below), so the
// large arrays of a verified buffer are copied in one memcpy instead of element by element.
template <class Out, class Wire>
void copy_structs(const fb::Vector<const Wire*>* in, std::vector<Out>& out) {
  static_assert(sizeof(Out) == sizeof(Wire) && std::is_trivially_copyable_v<Out>);
  out.clear();
  if (in == nullptr || in->size() == 0) return;
  out.resize(in->size());
  std::memcpy(out.data(), in->Data(), in->size() * sizeof(Wire));
}

#if !FLATBUFFERS_LITTLEENDIAN
#error "the struct copies in codec.cpp assume a little-endian host"
#endif
static_assert(offsetof(WallNode, x) == 8 && offsetof(WallNode, vy) == 32 && sizeof(WallNode) == 40);
static_assert(offsetof(WallSegment, element) == 8 && offsetof(WallSegment, side) == 12 && sizeof(WallSegment) == 16);
static_assert(offsetof(SegmentLoad, wetted) == 16 && sizeof(SegmentLoad) == 24);
static_assert(offsetof(NodalForce, fx) == 8 && sizeof(NodalForce) == 24);
static_assert(sizeof(Point) == sizeof(w::Point));

InterfaceData get(const w::InterfaceData* d) {
  InterfaceData out;
  if (d == nullptr) return out;
  if (const w::WallMesh* m = d->wall_mesh()) {
    WallMesh& mesh = out.wall_mesh.emplace();
    mesh.topology_version = m->topology_version();
    copy_structs(m->nodes(), mesh.nodes);
    copy_structs(m->segments(), mesh.segments);
    copy_structs(m->injection_points(), mesh.injection_points);
  }
  if (const w::WallLoads* l = d->wall_loads()) {
    WallLoads& loads = out.wall_loads.emplace();
    loads.topology_version = l->topology_version();
    copy_structs(l->segments(), loads.segments);
    // A bool copied as a byte may hold any value from the wire, and reading it as bool would
    // be undefined (found by the decoder fuzzer: a wetted byte of 17): the byte is read again
    // as a byte — from the raw vector, which need not be aligned (the fuzzer's second finding:
    // a struct accessor on a misaligned vector) — and any non-zero value is true.
    if (l->segments()) {
      const std::uint8_t* raw = l->segments()->Data();
      for (flatbuffers::uoffset_t i = 0; i < l->segments()->size(); ++i)
        loads.segments[i].wetted = raw[i * sizeof(w::SegmentLoad) + offsetof(SegmentLoad, wetted)] != 0;
    }
    copy_structs(l->nodal_forces(), loads.nodal_forces);
  }
  return out;
}

Diagnostics get(const w::Diagnostics* d) {
  Diagnostics out;
  if (d == nullptr) return out;
  out.residual = d->residual();
  out.converged = d->converged();
  out.substeps = d->substeps();
  out.wall_seconds = d->wall_seconds();
  if (const auto* v = d->scalars()) {
    for (const w::Scalar* s : *v) out.scalars.push_back({s->name()->str(), s->value()});
  }
  return out;
}

Body get_body(const w::Envelope& e) {
  switch (e.body_type()) {
    case w::Body_Hello: {
      const auto* m = e.body_as_Hello();
      Hello h{static_cast<Role>(m->role()), m->name()->str(), {}, m->pid(), str(m->host()),
              m->heartbeat_channel()};
      if (m->role() != w::Role_Solid && m->role() != w::Role_Fluid)
        throw ProtocolError("Hello from '" + h.name + "' has unknown role " +
                            std::to_string(static_cast<int>(m->role())) + " (expected 0 = solid, 1 = fluid)");
      if (const auto* caps = m->capabilities())
        for (const fb::String* c : *caps) h.capabilities.push_back(c->str());
      return h;
    }
    case w::Body_Configure: {
      const auto* m = e.body_as_Configure();
      return Configure{m->scene()->str(), m->start_time_s(), m->dt_s(), m->substeps(),
                       m->coupling_window(), m->heartbeat_interval_s(), m->peer_timeout_s(),
                       m->fields_path() ? m->fields_path()->str() : std::string()};
    }
    case w::Body_Advance: {
      const auto* m = e.body_as_Advance();
      return Advance{m->step(),         m->t_start_s(),    m->dt_s(),     m->n_steps(),
                     m->substeps(),     m->until_converged(), m->max_substeps(), m->tolerance(),
                     get(m->input()),   m->write_fields(), m->repeatable()};
    }
    case w::Body_AdvanceResult: {
      const auto* m = e.body_as_AdvanceResult();
      return AdvanceResult{m->step(), m->t_end_s(), get(m->output()), get(m->diagnostics())};
    }
    case w::Body_Checkpoint: return Checkpoint{e.body_as_Checkpoint()->id(), str(e.body_as_Checkpoint()->path())};
    case w::Body_Restore: return Restore{e.body_as_Restore()->id(), str(e.body_as_Restore()->path())};
    case w::Body_Finalize: return Finalize{str(e.body_as_Finalize()->reason())};
    case w::Body_Ack: {
      const auto* m = e.body_as_Ack();
      return Ack{get(m->output()), get(m->diagnostics())};
    }
    case w::Body_Error: {
      const auto* m = e.body_as_Error();
      return Error{m->message()->str(), m->step()};
    }
    case w::Body_Heartbeat: return Heartbeat{str(e.body_as_Heartbeat()->name())};
    default: break;
  }
  throw ProtocolError("message has unknown body type " + std::to_string(static_cast<int>(e.body_type())) +
                      " (this build knows types 1.." + std::to_string(static_cast<int>(w::Body_MAX)) + ")");
}

}  // namespace

struct Encoder::Impl {
  fb::FlatBufferBuilder builder{1 << 16};
};

Encoder::Encoder() : impl_(std::make_unique<Impl>()) {}
Encoder::~Encoder() = default;

template <class T>
std::span<const std::uint8_t> Encoder::encode(std::uint64_t seq, const T& message_body) {
  fb::FlatBufferBuilder& b = impl_->builder;
  b.Clear();  // keeps the allocation
  auto [type, body] = BodyWriter{b}(message_body);
  auto env = w::CreateEnvelope(b, kProtocolVersion, seq, type, body);
  // Size-prefixed, so that any truncation is detected, even one that only cuts padding.
  w::FinishSizePrefixedEnvelopeBuffer(b, env);
  return {b.GetBufferPointer(), b.GetSize()};
}

std::span<const std::uint8_t> Encoder::encode(std::uint64_t seq, const Body& body) {
  return std::visit([&](const auto& m) { return encode(seq, m); }, body);
}

template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Hello&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Configure&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Advance&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const AdvanceResult&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Checkpoint&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Restore&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Finalize&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Ack&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Error&);
template std::span<const std::uint8_t> Encoder::encode(std::uint64_t, const Heartbeat&);

std::vector<std::uint8_t> encode(const Message& message) {
  Encoder encoder;
  const auto bytes = encoder.encode(message);
  return {bytes.begin(), bytes.end()};
}

Message decode(std::span<const std::uint8_t> bytes) {
  // FlatBuffers reads scalars in place, so the buffer must be aligned; ZeroMQ keeps small
  // frames inside the message object at any address. Such frames are copied first.
  if (reinterpret_cast<std::uintptr_t>(bytes.data()) % alignof(std::max_align_t) != 0) {
    thread_local std::vector<std::max_align_t> aligned;
    aligned.resize((bytes.size() + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t));
    std::memcpy(aligned.data(), bytes.data(), bytes.size());
    return decode({reinterpret_cast<const std::uint8_t*>(aligned.data()), bytes.size()});
  }
  // Layout: 4-byte little-endian size prefix, then the FlatBuffer (identifier at its bytes 4..7).
  if (bytes.size() < 12 || !w::EnvelopeBufferHasIdentifier(bytes.data() + 4))
    throw ProtocolError("received a buffer of " + std::to_string(bytes.size()) +
                        " bytes that is not a hydrofrac message (file identifier 'HFRC' missing)");
  const std::uint32_t prefix = fb::ReadScalar<std::uint32_t>(bytes.data());
  if (prefix != bytes.size() - 4)
    throw ProtocolError("received a hydrofrac message whose size prefix says " + std::to_string(prefix) +
                        " bytes but which holds " + std::to_string(bytes.size() - 4) + " (truncated or padded)");
  fb::Verifier verifier(bytes.data(), bytes.size());
  if (!w::VerifySizePrefixedEnvelopeBuffer(verifier))
    throw ProtocolError("received a " + std::to_string(bytes.size()) +
                        "-byte hydrofrac message that fails FlatBuffers verification (corrupted or truncated)");
  const w::Envelope* env = w::GetSizePrefixedEnvelope(bytes.data());
  if (env->protocol_version() != kProtocolVersion)
    throw ProtocolError("peer speaks protocol version " + std::to_string(env->protocol_version()) +
                        ", this build speaks version " + std::to_string(kProtocolVersion));
  Message message{env->seq(), get_body(*env)};
  validate(message);  // the meaning, now that the layout is known to be safe
  return message;
}

}  // namespace hydrofrac::protocol
