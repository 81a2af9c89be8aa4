#include "hydrofrac/coupler/session.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::coupler {

using protocol::PeerError;
using protocol::Role;

namespace {

std::string seconds(double s) {
  std::ostringstream os;
  os.precision(3);
  os << s << " s";
  return os.str();
}

std::string describe(const PeerInfo& p) {
  return "participant '" + p.name + "' (" + std::string(protocol::to_string(p.role)) + ", pid " +
         std::to_string(p.pid) + " on " + p.host + ")";
}

}  // namespace

namespace {
std::optional<protocol::CurveServerOptions> curve_options(const TransportSettings& s) {
  if (!s.curve) return std::nullopt;
  return protocol::CurveServerOptions{protocol::read_curve_key_file(s.secret_key_file),
                                      protocol::read_authorized_keys(s.authorized_keys_file)};
}
}  // namespace

Session::Session(const TransportSettings& settings)
    : settings_(settings), channel_(settings.endpoint, settings.max_message_bytes, curve_options(settings)) {}

void Session::drop(const protocol::RawIncoming& raw, const std::string& why) {
  // Never ends a run: a stranger on the port (or a forged Hello) is logged with its source.
  const char* address = zmq_msg_gets(const_cast<zmq_msg_t*>(raw.frame.handle()), "Peer-Address");
  ++dropped_;
  if (dropped_ <= kDropLogLimit)
    std::fprintf(stderr, "[coupler] dropped a frame of %zu bytes from %s: %s%s\n", raw.frame.size(),
                 address ? (std::string("address ") + address).c_str() : "a local (ipc) connection", why.c_str(),
                 dropped_ == kDropLogLimit ? " (further drops are counted, not logged)" : "");
}

PeerInfo* Session::by_routing_id(const std::string& id) {
  for (auto& [role, p] : peers_)
    if (p.main_id == id || p.heartbeat_id == id) return &p;
  return nullptr;
}

const PeerInfo& Session::peer(Role role) const {
  auto it = peers_.find(role);
  if (it == peers_.end())
    throw PeerError("no " + std::string(protocol::to_string(role)) + " participant is connected");
  return it->second;
}

void Session::register_hello(const std::string& routing_id, const protocol::Hello& hello) {
  const bool wanted = std::find(expected_.begin(), expected_.end(), hello.role) != expected_.end();
  if (!wanted) {
    channel_.send(routing_id, protocol::Message{0, protocol::Error{
        "this run has no " + std::string(protocol::to_string(hello.role)) + " participant; '" + hello.name +
        "' is not needed (check the scene's sections)", 0}});
    return;
  }
  auto [it, fresh] = peers_.try_emplace(hello.role);
  PeerInfo& p = it->second;
  // A Hello for a connection slot that is taken (the role's command connection, or its
  // heartbeat connection) from another connection: a second participant or a forgery. It is
  // told so and dropped; the registered participant goes on undisturbed.
  const bool taken = hello.heartbeat_channel ? (!p.heartbeat_id.empty() && p.heartbeat_id != routing_id)
                                             : (!p.main_id.empty() && p.main_id != routing_id);
  if (!fresh && (taken || p.name != hello.name)) {
    channel_.send(routing_id, protocol::Message{0, protocol::Error{
        "a " + std::string(protocol::to_string(hello.role)) + " participant ('" + p.name + "') is already connected", 0}});
    rejected_hello_ = true;
    return;
  }
  p.name = hello.name;
  p.role = hello.role;
  p.pid = hello.pid;
  p.host = hello.host;
  if (hello.heartbeat_channel) {
    p.heartbeat_id = routing_id;
  } else {
    p.main_id = routing_id;
    p.capabilities = hello.capabilities;
  }
  p.last_seen = Clock::now();
}

void Session::send_heartbeats() {
  const auto now = Clock::now();
  if (now - last_heartbeat_sent_ < std::chrono::duration<double>(settings_.heartbeat_interval_s)) return;
  last_heartbeat_sent_ = now;
  for (auto& [role, p] : peers_)
    if (!p.main_id.empty()) channel_.send(p.main_id, protocol::Message{0, protocol::Heartbeat{"coupler"}});
}

std::optional<Session::Received> Session::poll_once(const std::string& context) {
  if (probe_) {
    try {
      probe_(context);
      exit_seen_.reset();
    } catch (const PeerError&) {
      // A peer that exits right after sending (its last reply, or an Error that says why) may
      // still have that message in flight: read what is there first, so that the reply is used
      // and the peer's own reason wins over a bare exit status. The probe reports the exit again
      // on the next call, so nothing is lost; the drain is bounded in time so that the other
      // peers' heartbeats cannot keep it going.
      const auto now = Clock::now();
      if (!exit_seen_) exit_seen_ = now;
      const auto left = std::chrono::milliseconds(kDrainOnExitMs) - (now - *exit_seen_);
      if (left <= Clock::duration::zero()) throw;
      std::optional<protocol::RawIncoming> raw =
          channel_.receive(std::chrono::duration_cast<std::chrono::milliseconds>(left) + std::chrono::milliseconds(1));
      if (!raw) throw;
      return handle(*raw, context);
    }
  }
  const auto now = Clock::now();
  for (auto& [role, p] : peers_) {
    const double silent = std::chrono::duration<double>(now - p.last_seen).count();
    if (silent > settings_.heartbeat_timeout_s)
      throw PeerError(describe(p) + " has sent nothing for " + seconds(silent) + " (heartbeat timeout " +
                      seconds(settings_.heartbeat_timeout_s) + ") " + context + "; it has died or hangs");
  }
  send_heartbeats();

  const auto wait = std::chrono::milliseconds(
      std::clamp(static_cast<int>(settings_.heartbeat_interval_s * 1000 / 2), 1, 50));
  std::optional<protocol::RawIncoming> raw = channel_.receive(wait);
  if (!raw) return std::nullopt;
  return handle(*raw, context);
}

void Session::forget(Role role) {
  auto it = peers_.find(role);
  if (it == peers_.end()) return;
  forgotten_.insert(it->second.main_id);
  forgotten_.insert(it->second.heartbeat_id);
  peers_.erase(it);
}

std::optional<Session::Received> Session::handle(const protocol::RawIncoming& raw, const std::string& context) {
  if (forgotten_.count(raw.peer)) {  // a finalized participant's last heartbeat
    ++late_ignored_;
    return std::nullopt;
  }
  PeerInfo* from = by_routing_id(raw.peer);
  protocol::Message message;
  try {
    message = protocol::decode(raw.bytes());
  } catch (const protocol::ProtocolError& e) {
    // A registered participant that sends garbage is broken: the run stops. Anyone else is
    // a stranger on the port: dropped.
    if (!from) {
      drop(raw, std::string("not a hydrofrac message (") + e.what() + ")");
      return std::nullopt;
    }
    throw PeerError("bad message from " + describe(*from) + " " + context + ": " + e.what());
  }
  if (auto* hello = std::get_if<protocol::Hello>(&message.body)) {
    rejected_hello_ = false;
    register_hello(raw.peer, *hello);
    if (rejected_hello_) {
      drop(raw, "a Hello for the " + std::string(protocol::to_string(hello->role)) + " role, which is taken");
      return std::nullopt;
    }
    if (!hello->heartbeat_channel)
      if (auto it = peers_.find(hello->role); it != peers_.end() && it->second.main_id == raw.peer) {
        // ZeroMQ's "Peer-Address" property: the source IP of a tcp connection.
        const char* address = zmq_msg_gets(const_cast<zmq_msg_t*>(raw.frame.handle()), "Peer-Address");
        it->second.address = address ? address : "";
      }
    return std::nullopt;
  }
  if (from == nullptr) {
    drop(raw, std::string(protocol::body_name(message.body)) + " from a connection that never said Hello");
    return std::nullopt;
  }
  from->last_seen = Clock::now();
  if (std::holds_alternative<protocol::Heartbeat>(message.body)) return std::nullopt;
  if (auto* err = std::get_if<protocol::Error>(&message.body))
    throw PeerError(describe(*from) + " reported an error at step " + std::to_string(err->step) + ": " + err->message);
  if (raw.peer != from->main_id)
    throw PeerError(describe(*from) + " sent " + std::string(protocol::body_name(message.body)) +
                    " on its heartbeat connection " + context);
  return Received{from->role, std::move(message)};
}

void Session::await_participants(const std::vector<Role>& roles) {
  expected_ = roles;
  const auto deadline = Clock::now() + std::chrono::duration<double>(settings_.connect_timeout_s);
  auto ready = [&] {
    return std::all_of(roles.begin(), roles.end(), [&](Role r) {
      auto it = peers_.find(r);
      return it != peers_.end() && !it->second.main_id.empty() && !it->second.heartbeat_id.empty();
    });
  };
  while (!ready()) {
    if (Clock::now() > deadline) {
      std::string missing;
      for (Role r : roles)
        if (auto it = peers_.find(r); it == peers_.end() || it->second.main_id.empty() || it->second.heartbeat_id.empty())
          missing += (missing.empty() ? "" : ", ") + std::string(protocol::to_string(r));
      throw PeerError("no " + missing + " participant connected to " + endpoint() + " within " +
                      seconds(settings_.connect_timeout_s) +
                      " (transport.connect_timeout_s); start it with --connect " + endpoint());
    }
    if (auto got = poll_once("while waiting for participants to connect"))
      throw PeerError(describe(peers_.at(got->role)) + " sent " + std::string(protocol::body_name(got->message.body)) +
                      " before it was configured");
  }
}

void Session::send(Role role, std::span<const std::uint8_t> command, std::uint64_t seq, std::string_view what_name,
                   std::uint64_t step) {
  PeerInfo& p = peers_.at(role);
  const std::string what(what_name);
  if (!channel_.send(p.main_id, command)) {
    // The connection is gone. If the launcher knows why (exit status, signal), say that.
    if (probe_) probe_("while the coupler sent " + what + " of step " + std::to_string(step));
    throw PeerError(describe(p) + " is not connected any more (sending " + what + " of step " +
                    std::to_string(step) + ")");
  }
  awaited_seq_[role] = seq;
}

protocol::Message Session::await_reply(Role role, std::uint64_t seq, std::string_view what_name, std::uint64_t step) {
  PeerInfo& p = peers_.at(role);
  const std::string what(what_name);
  const std::string expected = what == "Advance" ? "AdvanceResult" : "Ack";
  const std::string context = "while the coupler waited for the " + expected + " to " + what + " of step " +
                              std::to_string(step) + " from '" + p.name + "'";
  auto take = [&](protocol::Message m, Clock::time_point arrived) {
    awaited_seq_.erase(role);
    last_reply_time_ = arrived;
    return m;
  };
  if (auto it = pending_.find(role); it != pending_.end()) {
    Pending got = std::move(it->second);
    pending_.erase(it);
    if (got.message.seq != seq || protocol::body_name(got.message.body) != expected)
      throw PeerError(describe(p) + " sent an unexpected " + std::string(protocol::body_name(got.message.body)) +
                      " (seq " + std::to_string(got.message.seq) + ") " + context);
    return take(std::move(got.message), got.arrived);
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(settings_.reply_timeout_s);
  for (;;) {
    if (Clock::now() > deadline)
      throw PeerError(describe(p) + " is alive but did not answer " + what + " of step " + std::to_string(step) +
                      " within " + seconds(settings_.reply_timeout_s) + " (transport.reply_timeout_s)");
    std::optional<Received> got = poll_once(context);
    if (!got) continue;
    const std::string_view name = protocol::body_name(got->message.body);
    if (got->role != role) {
      // Another peer computing at the same time (parallel schemes) answered first: keep it.
      auto other = awaited_seq_.find(got->role);
      if (other != awaited_seq_.end() && other->second == got->message.seq && !pending_.count(got->role)) {
        pending_[got->role] = Pending{std::move(got->message), Clock::now()};
        continue;
      }
    }
    if (got->role != role || got->message.seq != seq || name != expected)
      throw PeerError(describe(peers_.at(got->role)) + " sent an unexpected " + std::string(name) + " (seq " +
                      std::to_string(got->message.seq) + ") " + context);
    return take(std::move(got->message), Clock::now());
  }
}

void Session::broadcast_error(const std::string& message, std::uint64_t step) {
  for (auto& [role, p] : peers_) {
    if (p.main_id.empty()) continue;
    try {
      channel_.send(p.main_id, protocol::Message{0, protocol::Error{message, step}});
    } catch (...) {
    }
  }
}

}  // namespace hydrofrac::coupler
