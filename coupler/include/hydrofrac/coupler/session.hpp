#pragma once
// The coupler's side of the transport: the bound endpoint, the registry of participants that
// said Hello, and request/answer exchanges with timeouts and liveness checks.
//
// While it waits for an answer the session keeps every peer honest: it sends heartbeats to
// all of them, expects heartbeats from all of them, asks the launcher whether a child process
// has exited, and turns each failure into a PeerError naming the peer, the message and the step.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hydrofrac/coupler/run_settings.hpp"
#include "hydrofrac/messages/channel.hpp"
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::coupler {

struct PeerInfo {
  std::string name;
  protocol::Role role = protocol::Role::Solid;
  std::int64_t pid = 0;
  std::string host;
  std::string address;       // the command connection's remote IP as ZeroMQ saw it ("" for ipc)
  std::string main_id;       // routing id of its command connection
  std::string heartbeat_id;  // routing id of its heartbeat connection ("" until it connects)
  std::vector<std::string> capabilities;
  std::chrono::steady_clock::time_point last_seen;
};

class Session {
 public:
  using Probe = std::function<void(const std::string& context)>;

  explicit Session(const TransportSettings& settings);

  const std::string& endpoint() const { return channel_.endpoint(); }
  // Called in every wait loop (e.g. ProcessLauncher::check); may throw.
  void set_probe(Probe probe) { probe_ = std::move(probe); }

  // Waits until one participant of each role in `roles` has opened both its connections.
  // Throws PeerError after connect_timeout_s naming who is missing.
  void await_participants(const std::vector<protocol::Role>& roles);

  const PeerInfo& peer(protocol::Role role) const;

  // Sends `body` (a protocol message type) to the participant of `role` and returns its answer
  // (an AdvanceResult for an Advance, an Ack otherwise). `step` is for error messages.
  template <class T>
  protocol::Message request(protocol::Role role, const T& body, std::uint64_t step) {
    const std::uint64_t seq = next_seq_++;
    send(role, encoder_.encode(seq, body), seq, protocol::body_name<T>(), step);
    return await_reply(role, seq, protocol::body_name<T>(), step);
  }

  // The same in two halves, so that several participants compute at once (the parallel
  // schemes): send_request returns the sequence number that await_reply waits for. A reply
  // that arrives while the session waits for another peer's is kept until asked for.
  template <class T>
  std::uint64_t send_request(protocol::Role role, const T& body, std::uint64_t step) {
    const std::uint64_t seq = next_seq_++;
    send(role, encoder_.encode(seq, body), seq, protocol::body_name<T>(), step);
    return seq;
  }
  // Waits for the answer to `what` (the message name sent) with sequence number `seq`.
  protocol::Message await_reply(protocol::Role role, std::uint64_t seq, std::string_view what, std::uint64_t step);
  // When the reply last returned by await_reply arrived (for round-trip times).
  std::chrono::steady_clock::time_point last_reply_time() const { return last_reply_time_; }

  // The participant of `role` has been finalized: it is no longer watched or told anything.
  // Its connections' late messages (a heartbeat sent while it was exiting) are dropped.
  void forget(protocol::Role role);
  // Frames from forgotten participants' connections, dropped unread so far.
  std::uint64_t late_frames_ignored() const { return late_ignored_; }

  // Frames dropped so far: from connections that never said Hello, undecodable ones from
  // strangers, Hellos for a taken role (each logged with its source, the first kDropLogLimit).
  std::uint64_t dropped_frames() const { return dropped_; }
  static constexpr std::uint64_t kDropLogLimit = 20;

  // Best effort, never throws: tells every peer that the run stops.
  void broadcast_error(const std::string& message, std::uint64_t step);

 private:
  using Clock = std::chrono::steady_clock;

  // One pass of the wait loop: liveness, heartbeats, one receive. Returns a decoded message
  // from a registered peer's command connection (with that peer's role), or nothing.
  struct Received {
    protocol::Role role;
    protocol::Message message;
  };
  std::optional<Received> poll_once(const std::string& context);
  // Verifies and dispatches one incoming envelope; returns it if it is a command reply.
  std::optional<Received> handle(const protocol::RawIncoming& raw, const std::string& context);
  // How long to wait for a message still in flight from a peer that has exited.
  static constexpr int kDrainOnExitMs = 100;
  std::optional<Clock::time_point> exit_seen_;
  std::set<std::string> forgotten_;  // routing ids of finalized participants
  std::uint64_t late_ignored_ = 0;
  void send(protocol::Role role, std::span<const std::uint8_t> command, std::uint64_t seq, std::string_view what,
            std::uint64_t step);
  // Replies that arrived while another peer's was awaited, with their arrival time.
  struct Pending {
    protocol::Message message;
    Clock::time_point arrived;
  };
  std::map<protocol::Role, Pending> pending_;
  std::map<protocol::Role, std::uint64_t> awaited_seq_;  // sent and not yet answered, per peer
  Clock::time_point last_reply_time_{};
  void register_hello(const std::string& routing_id, const protocol::Hello& hello);
  void drop(const protocol::RawIncoming& raw, const std::string& why);
  std::uint64_t dropped_ = 0;
  bool rejected_hello_ = false;  // set by register_hello for the Hello it just refused
  void send_heartbeats();
  PeerInfo* by_routing_id(const std::string& id);

  TransportSettings settings_;
  protocol::RouterChannel channel_;
  protocol::Encoder encoder_;
  Probe probe_;
  std::map<protocol::Role, PeerInfo> peers_;
  std::vector<protocol::Role> expected_;
  std::uint64_t next_seq_ = 1;
  Clock::time_point last_heartbeat_sent_{};
};

}  // namespace hydrofrac::coupler
