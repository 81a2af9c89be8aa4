#include "hydrofrac/coupler/participant.hpp"

#include <chrono>

#include "hydrofrac/coupler/session.hpp"

namespace hydrofrac::coupler {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

RemoteParticipant::RemoteParticipant(Session& session, protocol::Role role)
    : session_(session), role_(role), name_(session.peer(role).name) {}

template <class T>
protocol::Ack RemoteParticipant::ack(const T& body, std::uint64_t step) {
  return std::get<protocol::Ack>(session_.request(role_, body, step).body);
}

protocol::Ack RemoteParticipant::configure(const protocol::Configure& request) { return ack(request, 0); }

protocol::AdvanceResult RemoteParticipant::advance(const protocol::Advance& request) {
  step_ = request.step;
  const auto start = Clock::now();
  auto reply = session_.request(role_, request, request.step);
  last_round_trip_s_ = since(start);
  auto result = std::get<protocol::AdvanceResult>(std::move(reply.body));
  topology_.check(result, name_, step_);
  return result;
}

void RemoteParticipant::start_advance(const protocol::Advance& request) {
  step_ = request.step;
  started_at_ = Clock::now();
  started_seq_ = session_.send_request(role_, request, request.step);
}

protocol::AdvanceResult RemoteParticipant::finish_advance() {
  auto reply = session_.await_reply(role_, started_seq_, "Advance", step_);
  last_round_trip_s_ = std::chrono::duration<double>(session_.last_reply_time() - started_at_).count();
  auto result = std::get<protocol::AdvanceResult>(std::move(reply.body));
  topology_.check(result, name_, step_);
  return result;
}

void RemoteParticipant::checkpoint(std::uint32_t id) {
  ack(protocol::Checkpoint{id, {}}, step_);
  topology_.checkpoint(id);
}

void RemoteParticipant::restore(std::uint32_t id) {
  ack(protocol::Restore{id, {}}, step_);
  topology_.restore(id);
}

void RemoteParticipant::write_restart(const std::string& path) { ack(protocol::Checkpoint{0, path}, step_); }

// A restarted participant's topology order starts from the version it reports next.
void RemoteParticipant::read_restart(const std::string& path) { ack(protocol::Restore{0, path}, step_); }

void RemoteParticipant::finalize(const std::string& reason) { ack(protocol::Finalize{reason}, step_); }

protocol::AdvanceResult InProcessParticipant::advance(const protocol::Advance& request) {
  const auto start = Clock::now();
  protocol::AdvanceResult result = solver_->advance(request);
  result.step = request.step;
  last_round_trip_s_ = since(start);
  result.diagnostics.wall_seconds = last_round_trip_s_;
  return result;
}

}  // namespace hydrofrac::coupler
