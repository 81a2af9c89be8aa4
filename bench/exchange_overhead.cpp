// Per-exchange cost of the coupler's Advance round trip (Session + codec + verifier +
// participant runtime, over real ZeroMQ sockets) against a bare ZeroMQ ROUTER/DEALER round trip
// carrying the same number of bytes each way, for wall meshes of 1e3, 1e4 and 1e5 nodes, over
// ipc and tcp. Prints a Markdown table (the numbers in docs/performance.md come from it).
//
// Usage: hydrofrac-bench-exchange [repetitions]
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "hydrofrac/messages/curve_keys.hpp"

#include "hydrofrac/coupler/participant.hpp"
#include "hydrofrac/coupler/session.hpp"
#include "hydrofrac/messages/allocator_tuning.hpp"
#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/participant_runtime.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace hydrofrac;

// A fluid that answers every Advance with the walls it was given: the same payload both ways.
class EchoSolver final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Fluid; }
  protocol::Ack configure(const protocol::Configure&) override { return {}; }
  protocol::AdvanceResult advance(const protocol::Advance& a) override {
    protocol::AdvanceResult r;
    r.output = a.input;
    return r;
  }
  void checkpoint(std::uint32_t) override {}
  void restore(std::uint32_t) override {}
};

protocol::WallMesh ring(std::size_t n) {
  protocol::WallMesh m;
  m.topology_version = 1;
  for (std::size_t i = 0; i < n; ++i)
    m.nodes.push_back({static_cast<std::uint32_t>(i), 1.0 * i, 2.0 * i, 0.1, 0.2});
  for (std::size_t i = 0; i < n; ++i)
    m.segments.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>((i + 1) % n),
                          static_cast<std::uint32_t>(i), 0});
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median seconds per Advance round trip through the real coupler-side stack.
double protocol_round_trip(const std::string& endpoint, std::size_t nodes, int reps, std::size_t* bytes) {
  coupler::TransportSettings t;
  t.endpoint = endpoint;
  t.heartbeat_interval_s = 0.5;
  t.heartbeat_timeout_s = 10;
  coupler::Session session(t);
  EchoSolver solver;
  std::thread participant([&] {
    protocol::ParticipantOptions o;
    o.endpoint = session.endpoint();
    o.peer_timeout_s = 30;
    protocol::run_participant(solver, o);
  });
  session.await_participants({protocol::Role::Fluid});
  coupler::RemoteParticipant fluid(session, protocol::Role::Fluid);
  fluid.configure(protocol::Configure{"", 0, 1, 1, 1, 0.5, 10});
  protocol::Advance a;
  a.dt_s = 1e-4;  // a valid window (decoded messages are checked: message_validation.hpp)
  a.input.wall_mesh = ring(nodes);
  *bytes = protocol::encode(protocol::Message{1, a}).size();
  std::vector<double> samples;
  for (int r = 0; r < reps + 3; ++r) {
    a.step = r;
    const auto start = Clock::now();
    fluid.advance(a);
    if (r >= 3) samples.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  fluid.finalize("bench done");
  participant.join();
  return median(samples);
}

// Median seconds per bare ROUTER/DEALER echo of `bytes` bytes; with `curve`, both ends
// encrypt (CURVE, fresh key pairs; the handshake is outside the timed loop).
double bare_round_trip(const std::string& endpoint, std::size_t bytes, int reps, bool curve = false) {
  zmq::context_t ctx;
  zmq::socket_t router(ctx, zmq::socket_type::router);
  const protocol::CurveKeyPair server = curve ? protocol::generate_curve_key_pair() : protocol::CurveKeyPair{};
  const protocol::CurveKeyPair client = curve ? protocol::generate_curve_key_pair() : protocol::CurveKeyPair{};
  if (curve) {
    router.set(zmq::sockopt::curve_server, 1);
    router.set(zmq::sockopt::curve_secretkey, server.secret_z85);
  }
  router.bind(endpoint);
  const std::string bound = router.get(zmq::sockopt::last_endpoint);
  std::thread echo([&] {
    zmq::context_t c2;
    zmq::socket_t dealer(c2, zmq::socket_type::dealer);
    if (curve) {
      dealer.set(zmq::sockopt::curve_serverkey, server.public_z85);
      dealer.set(zmq::sockopt::curve_publickey, client.public_z85);
      dealer.set(zmq::sockopt::curve_secretkey, client.secret_z85);
    }
    dealer.connect(bound);
    dealer.send(zmq::str_buffer("hi"), zmq::send_flags::none);
    for (int r = 0; r < reps + 3; ++r) {
      zmq::message_t m;
      (void)dealer.recv(m);
      dealer.send(m, zmq::send_flags::none);
    }
  });
  zmq::message_t id, hello;
  (void)router.recv(id);
  (void)router.recv(hello);
  std::vector<std::uint8_t> payload(bytes, 0x5a);
  std::vector<double> samples;
  for (int r = 0; r < reps + 3; ++r) {
    const auto start = Clock::now();
    router.send(zmq::buffer(id.to_string()), zmq::send_flags::sndmore);
    router.send(zmq::buffer(payload), zmq::send_flags::none);
    zmq::message_t rid, reply;
    (void)router.recv(rid);
    (void)router.recv(reply);
    if (r >= 3) samples.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  echo.join();
  return median(samples);
}

}  // namespace

int main(int argc, char** argv) {
  // As the coupler and participant processes do; HYDROFRAC_BENCH_DEFAULT_MALLOC=1 measures without.
  if (!std::getenv("HYDROFRAC_BENCH_DEFAULT_MALLOC")) protocol::keep_large_buffers_in_heap();
  const int reps = argc > 1 ? std::max(5, std::atoi(argv[1])) : 200;
  std::printf("| transport | wall nodes | message bytes | bare ZeroMQ round trip [us] | coupler Advance round trip [us] | ratio | coupler throughput [MB/s both ways] |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string kind : {"ipc", "tcp"}) {
    for (std::size_t nodes : {1000u, 10000u, 100000u}) {
      const int n = nodes >= 100000 ? std::max(5, reps / 10) : reps;
      const std::string endpoint = kind == "ipc" ? "ipc:///tmp/hydrofrac-bench-" + std::to_string(::getpid()) + ".sock"
                                                 : "tcp://127.0.0.1:*";
      std::size_t bytes = 0;
      const double proto = protocol_round_trip(endpoint, nodes, n, &bytes);
      const double bare = bare_round_trip(endpoint, bytes, n);
      std::printf("| %s | %zu | %zu | %.1f | %.1f | %.2f | %.0f |\n", kind.c_str(), nodes, bytes, bare * 1e6,
                  proto * 1e6, proto / bare, 2.0 * bytes / proto / 1e6);
      std::fflush(stdout);
    }
  }
  // CURVE (transport.curve = true) against plaintext, the same bare echo over tcp.
  std::printf("\n| payload bytes | plaintext round trip [us] | CURVE round trip [us] | CURVE extra [us] | ratio |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  for (std::size_t bytes : {std::size_t{4} << 10, std::size_t{64} << 10, std::size_t{1} << 20, std::size_t{8} << 20}) {
    const int n = bytes >= (std::size_t{1} << 20) ? std::max(5, reps / 10) : reps;
    const double plain = bare_round_trip("tcp://127.0.0.1:*", bytes, n);
    const double secure = bare_round_trip("tcp://127.0.0.1:*", bytes, n, true);
    std::printf("| %zu | %.1f | %.1f | %.1f | %.2f |\n", bytes, plain * 1e6, secure * 1e6, (secure - plain) * 1e6,
                secure / plain);
    std::fflush(stdout);
  }
  return 0;
}
