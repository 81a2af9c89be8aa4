#include "hydrofrac/messages/participant_runtime.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

#include "hydrofrac/messages/allocator_tuning.hpp"
#include "hydrofrac/messages/channel.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

void Solver::write_restart(const std::string& path) {
  throw std::runtime_error("this " + std::string(to_string(role())) + " solver cannot write restart files (asked for '" +
                           path + "'); run without run.restart_interval_s");
}

void Solver::read_restart(const std::string& path) {
  throw std::runtime_error("this " + std::string(to_string(role())) + " solver cannot read restart files (asked for '" +
                           path + "')");
}

namespace {

using Clock = std::chrono::steady_clock;

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("unknown");
}

Hello make_hello(const Solver& solver, const std::string& name, bool heartbeat_channel) {
  return Hello{solver.role(), name, solver.capabilities(), static_cast<std::int64_t>(getpid()),
               host_name(), heartbeat_channel};
}

// Sends a Heartbeat every interval on its own connection, so that a solver busy inside a long
// advance still shows it is alive.
class HeartbeatThread {
 public:
  HeartbeatThread(zmq::context_t& context, const std::string& endpoint, Hello hello,
                  double interval_s, std::optional<CurveClientOptions> curve, int send_timeout_ms)
      : interval_s_(interval_s) {
    thread_ = std::thread([this, &context, endpoint, hello = std::move(hello), curve = std::move(curve), send_timeout_ms] {
      try {
        DealerChannel channel(context, endpoint, curve, send_timeout_ms);
        channel.send(Message{0, hello});
        std::unique_lock lock(mutex_);
        while (!stop_) {
          channel.send(Message{0, Heartbeat{hello.name}});
          wake_.wait_for(lock, millis(interval_s_.load()), [this] { return stop_; });
        }
      } catch (const std::exception&) {
        // The command connection meets the same failure and reports it; this thread just ends.
      }
    });
  }
  ~HeartbeatThread() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void set_interval(double seconds) { interval_s_ = seconds; }

 private:
  std::atomic<double> interval_s_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace

int run_participant(Solver& solver, const ParticipantOptions& options) {
  const std::string name = options.name.empty() ? std::string(to_string(solver.role())) : options.name;
  std::optional<CurveClientOptions> curve;
  if (options.curve_key_file.empty() != options.coupler_public_key.empty())
    throw TransportError("participant '" + name + "': CURVE needs both --curve-key and --coupler-key");
  if (!options.curve_key_file.empty())
    curve = CurveClientOptions{read_curve_key_file(options.curve_key_file), read_curve_public_key(options.coupler_public_key)};
  zmq::context_t context(1);
  // Sends give up after the peer timeout: a coupler that never accepts the connection ends
  // this process with a message instead of a hang.
  const int send_timeout_ms = static_cast<int>(std::min(options.peer_timeout_s, 1e6) * 1000.0);
  DealerChannel channel(context, options.endpoint, curve, send_timeout_ms);
  channel.send(Message{0, make_hello(solver, name, false)});
  HeartbeatThread heartbeat(context, options.endpoint, make_hello(solver, name, true),
                            options.heartbeat_interval_s, curve, send_timeout_ms);

  double peer_timeout_s = options.peer_timeout_s;
  std::uint64_t step = 0;
  auto last_heard = Clock::now();
  for (;;) {
    std::optional<Message> in = channel.receive(millis(0.1));
    if (!in) {
      const double silent_s = std::chrono::duration<double>(Clock::now() - last_heard).count();
      if (silent_s > peer_timeout_s)
        throw PeerError("participant '" + name + "': no message from the coupler at " + options.endpoint +
                        " for " + std::to_string(silent_s) + " s (limit " + std::to_string(peer_timeout_s) +
                        " s) after step " + std::to_string(step) + "; is the coupler running at that address?");
      continue;
    }
    last_heard = Clock::now();
    const std::uint64_t seq = in->seq;
    try {
      if (std::holds_alternative<Heartbeat>(in->body)) continue;
      if (auto* c = std::get_if<Configure>(&in->body)) {
        peer_timeout_s = c->peer_timeout_s;
        heartbeat.set_interval(c->heartbeat_interval_s);
        channel.send(Message{seq, solver.configure(*c)});
      } else if (auto* a = std::get_if<Advance>(&in->body)) {
        step = a->step;
        const auto start = Clock::now();
        AdvanceResult result = solver.advance(*a);
        result.step = a->step;
        result.diagnostics.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        channel.send(Message{seq, std::move(result)});
      } else if (auto* cp = std::get_if<Checkpoint>(&in->body)) {
        if (cp->path.empty()) solver.checkpoint(cp->id);
        else solver.write_restart(cp->path);
        channel.send(Message{seq, Ack{}});
      } else if (auto* r = std::get_if<Restore>(&in->body)) {
        if (r->path.empty()) solver.restore(r->id);
        else solver.read_restart(r->path);
        channel.send(Message{seq, Ack{}});
      } else if (std::holds_alternative<Finalize>(in->body)) {
        solver.finish();
        channel.send(Message{seq, Ack{}});
        return 0;
      } else if (auto* e = std::get_if<Error>(&in->body)) {
        std::fprintf(stderr, "participant '%s': the coupler stopped the run: %s\n", name.c_str(),
                     e->message.c_str());
        return 1;
      } else {
        throw ProtocolError("participant '" + name + "' received an unexpected " +
                            std::string(body_name(in->body)) + " from the coupler");
      }
    } catch (const std::exception& e) {
      // Tell the coupler before leaving, so it can name this participant and this step.
      channel.send(Message{seq, Error{e.what(), step}});
      throw;
    }
  }
}

int participant_main(int argc, char** argv, const std::string& description,
                     const std::function<std::unique_ptr<Solver>()>& make) {
  CLI::App app(description);
  ParticipantOptions options;
  app.add_option("--connect", options.endpoint, "the coupler's endpoint, e.g. tcp://127.0.0.1:5555")->required();
  app.add_option("--name", options.name, "participant name (default: the role)");
  app.add_option("--timeout", options.peer_timeout_s, "seconds of silence from the coupler before giving up")
      ->check(CLI::PositiveNumber);
  app.add_option("--curve-key", options.curve_key_file,
                 "this participant's CURVE key file (hydrofrac-keygen), for a coupler with transport.curve = true");
  app.add_option("--coupler-key", options.coupler_public_key, "the coupler's public key: its .pub file or the key");
  CLI11_PARSE(app, argc, argv);
  keep_large_buffers_in_heap();
  try {
    std::unique_ptr<Solver> solver = make();
    return run_participant(*solver, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", app.get_name().empty() ? argv[0] : app.get_name().c_str(), e.what());
    return 1;
  }
}

}  // namespace hydrofrac::protocol
