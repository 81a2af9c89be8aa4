#pragma once
// The coupler's handle on one solver. Coupling schemes talk only to this interface, in the
// protocol's order: configure, then advance / checkpoint / restore, then finalize.
// RemoteParticipant speaks the protocol over the transport; InProcessParticipant calls a
// protocol::Solver directly (unit tests of schemes, no sockets).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "hydrofrac/coupler/topology_order.hpp"
#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::coupler {

class Session;

class Participant {
 public:
  virtual ~Participant() = default;

  virtual protocol::Role role() const = 0;
  virtual std::string name() const = 0;

  virtual protocol::Ack configure(const protocol::Configure& request) = 0;
  virtual protocol::AdvanceResult advance(const protocol::Advance& request) = 0;
  // advance() in two halves, so that a parallel scheme lets several participants compute at
  // once: start_advance sends the request, finish_advance waits for its answer. Participants
  // that cannot overlap (in-process ones) compute in finish_advance.
  virtual void start_advance(const protocol::Advance& request) { started_ = request; }
  virtual protocol::AdvanceResult finish_advance() { return advance(started_); }
  virtual void checkpoint(std::uint32_t id) = 0;
  virtual void restore(std::uint32_t id) = 0;
  // The whole state to / from a restart file at `path` on the participant's machine
  // (run.restart_interval_s): between windows only.
  virtual void write_restart(const std::string& path) = 0;
  virtual void read_restart(const std::string& path) = 0;
  virtual void finalize(const std::string& reason) = 0;

  // Wall-clock seconds of the last advance as seen by the coupler (compute + communication).
  double last_round_trip_s() const { return last_round_trip_s_; }

 protected:
  double last_round_trip_s_ = 0;

 private:
  protocol::Advance started_;
};

class RemoteParticipant final : public Participant {
 public:
  // The participant of `role` must have said Hello to `session`.
  RemoteParticipant(Session& session, protocol::Role role);
  protocol::Role role() const override { return role_; }
  std::string name() const override { return name_; }
  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void start_advance(const protocol::Advance& request) override;
  protocol::AdvanceResult finish_advance() override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;
  void finalize(const std::string& reason) override;

 private:
  std::uint64_t started_seq_ = 0;
  std::chrono::steady_clock::time_point started_at_{};
  TopologyOrder topology_;
  template <class T>
  protocol::Ack ack(const T& body, std::uint64_t step);
  Session& session_;
  protocol::Role role_;
  std::string name_;
  std::uint64_t step_ = 0;
};

class InProcessParticipant final : public Participant {
 public:
  InProcessParticipant(std::unique_ptr<protocol::Solver> solver, std::string name)
      : solver_(std::move(solver)), name_(std::move(name)) {}
  protocol::Role role() const override { return solver_->role(); }
  std::string name() const override { return name_; }
  protocol::Ack configure(const protocol::Configure& request) override { return solver_->configure(request); }
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override { solver_->checkpoint(id); }
  void restore(std::uint32_t id) override { solver_->restore(id); }
  void write_restart(const std::string& path) override { solver_->write_restart(path); }
  void read_restart(const std::string& path) override { solver_->read_restart(path); }
  void finalize(const std::string&) override {}

 private:
  std::unique_ptr<protocol::Solver> solver_;
  std::string name_;
};

}  // namespace hydrofrac::coupler
