#include "hydrofrac/messages/message_validation.hpp"

#include <cmath>
#include <sstream>
#include <algorithm>
#include <utility>
#include <vector>

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

namespace {

class Check {
 public:
  explicit Check(std::string_view message) : message_(message) {}

  [[noreturn]] void fail(const std::string& field, const std::string& value, const std::string& rule) const {
    throw ProtocolError("received " + std::string(message_) + " with " + field + " = " + value + ": " + rule);
  }
  void finite(const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(field, number(v), "must be finite");
  }
  static std::string number(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  }

  // Field names are built only on a failure: the checks run on every message (1e5 nodes in
  // well under a millisecond).
  void finite_at(const std::string& at, const char* array, std::size_t i, const char* field, double v) const {
    if (!std::isfinite(v)) fail(at + "." + array + "[" + std::to_string(i) + "]." + field, number(v), "must be finite");
  }

  void walls(const WallMesh& m, const std::string& at) const {
    std::uint32_t max_id = 0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const WallNode& n = m.nodes[i];
      if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.vx) && std::isfinite(n.vy))) {
        finite_at(at, "nodes", i, "x", n.x);
        finite_at(at, "nodes", i, "y", n.y);
        finite_at(at, "nodes", i, "vx", n.vx);
        finite_at(at, "nodes", i, "vy", n.vy);
      }
      max_id = std::max(max_id, n.id);
    }
    // Ids: a bitmap when they are dense (the solid numbers its nodes), sorted otherwise.
    const bool dense = max_id < 16 * m.nodes.size() + 1024;
    std::vector<std::uint64_t> seen;
    std::vector<std::uint32_t> sorted;
    if (dense) {
      seen.assign(max_id / 64 + 1, 0);
      for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const std::uint32_t id = m.nodes[i].id;
        std::uint64_t& word = seen[id / 64];
        const std::uint64_t bit = std::uint64_t{1} << (id % 64);
        if (word & bit) fail(at + ".nodes[" + std::to_string(i) + "].id", std::to_string(id), "the id repeats an earlier node's");
        word |= bit;
      }
    } else {
      sorted.reserve(m.nodes.size());
      for (const WallNode& n : m.nodes) sorted.push_back(n.id);
      std::sort(sorted.begin(), sorted.end());
      const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
      if (dup != sorted.end()) {
        // Name the second node with that id.
        bool first = true;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
          if (m.nodes[i].id == *dup && !std::exchange(first, false))
            fail(at + ".nodes[" + std::to_string(i) + "].id", std::to_string(*dup), "the id repeats an earlier node's");
      }
    }
    auto known = [&](std::uint32_t id) {
      if (dense) return id <= max_id && (seen[id / 64] >> (id % 64) & 1) != 0;
      return std::binary_search(sorted.begin(), sorted.end(), id);
    };
    for (std::size_t s = 0; s < m.segments.size(); ++s) {
      const WallSegment& seg = m.segments[s];
      if (known(seg.n1) && known(seg.n2) && seg.n1 != seg.n2) continue;
      const std::string segment = at + ".segments[" + std::to_string(s) + "]";
      if (!known(seg.n1)) fail(segment + ".n1", std::to_string(seg.n1), "names no node of the wall mesh");
      if (!known(seg.n2)) fail(segment + ".n2", std::to_string(seg.n2), "names no node of the wall mesh");
      fail(segment + ".n2", std::to_string(seg.n2), "equals n1 (a segment needs two nodes)");
    }
    for (std::size_t p = 0; p < m.injection_points.size(); ++p) {
      finite_at(at, "injection_points", p, "x", m.injection_points[p].x);
      finite_at(at, "injection_points", p, "y", m.injection_points[p].y);
    }
  }

  void loads(const WallLoads& l, const std::string& at) const {
    for (std::size_t s = 0; s < l.segments.size(); ++s) {
      finite_at(at, "segments", s, "pressure_pa", l.segments[s].pressure_pa);
      finite_at(at, "segments", s, "shear_pa", l.segments[s].shear_pa);
    }
    for (std::size_t f = 0; f < l.nodal_forces.size(); ++f) {
      finite_at(at, "nodal_forces", f, "fx", l.nodal_forces[f].fx);
      finite_at(at, "nodal_forces", f, "fy", l.nodal_forces[f].fy);
    }
  }

  void data(const InterfaceData& d, const std::string& at) const {
    if (d.wall_mesh) walls(*d.wall_mesh, at + ".wall_mesh");
    if (d.wall_loads) loads(*d.wall_loads, at + ".wall_loads");
  }

 private:
  std::string_view message_;
};

}  // namespace

void validate(const Message& message) {
  const Check c(body_name(message.body));
  if (const auto* a = std::get_if<Advance>(&message.body)) {
    if (!(a->dt_s > 0) || !std::isfinite(a->dt_s)) c.fail("dt_s", Check::number(a->dt_s), "must be a finite step > 0");
    c.finite("t_start_s", a->t_start_s);
    if (a->n_steps < 1) c.fail("n_steps", std::to_string(a->n_steps), "must be at least 1");
    if (a->substeps < 1) c.fail("substeps", std::to_string(a->substeps), "must be at least 1");
    if (!(a->tolerance >= 0) || !std::isfinite(a->tolerance))
      c.fail("tolerance", Check::number(a->tolerance), "must be finite and >= 0");
    c.data(a->input, "input");
  } else if (const auto* r = std::get_if<AdvanceResult>(&message.body)) {
    c.finite("t_end_s", r->t_end_s);
    c.data(r->output, "output");
  } else if (const auto* k = std::get_if<Ack>(&message.body)) {
    c.data(k->output, "output");
  } else if (const auto* g = std::get_if<Configure>(&message.body)) {
    if (!(g->dt_s >= 0) || !std::isfinite(g->dt_s))
      c.fail("dt_s", Check::number(g->dt_s), "must be finite and >= 0 (0: the fluid chooses)");
    if (!(g->heartbeat_interval_s > 0) || !std::isfinite(g->heartbeat_interval_s))
      c.fail("heartbeat_interval_s", Check::number(g->heartbeat_interval_s), "must be finite and > 0");
    if (!(g->peer_timeout_s > 0) || !std::isfinite(g->peer_timeout_s))
      c.fail("peer_timeout_s", Check::number(g->peer_timeout_s), "must be finite and > 0");
  }
}

}  // namespace hydrofrac::protocol
