// The coupler's session against participants played by bare DealerChannels over real ZeroMQ:
// a participant that was finalized may still send a heartbeat while it exits; that must not
// stop the run while the coupler finalizes the next one (a race seen under load in CI-like runs).
#include "hydrofrac/coupler/session.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "hydrofrac/coupler/participant.hpp"
#include "hydrofrac/messages/channel.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::coupler {
namespace {

using protocol::DealerChannel;
using protocol::Message;
using protocol::Role;

TEST(Session, LateHeartbeatOfAFinalizedParticipantIsIgnored) {
  TransportSettings t;
  t.endpoint = "ipc://" + testing::scratch_dir("session_late_heartbeat") + "/s.sock";
  t.heartbeat_interval_s = 0.05;
  t.heartbeat_timeout_s = 5;
  t.connect_timeout_s = 5;
  t.reply_timeout_s = 5;
  Session session(t);
  zmq::context_t context(1);
  DealerChannel solid(context, session.endpoint()), solid_beat(context, session.endpoint());
  DealerChannel fluid(context, session.endpoint()), fluid_beat(context, session.endpoint());
  solid.send(Message{0, protocol::Hello{Role::Solid, "solid", {}, 1, "here", false}});
  solid_beat.send(Message{0, protocol::Hello{Role::Solid, "solid", {}, 1, "here", true}});
  fluid.send(Message{0, protocol::Hello{Role::Fluid, "fluid", {}, 2, "here", false}});
  fluid_beat.send(Message{0, protocol::Hello{Role::Fluid, "fluid", {}, 2, "here", true}});
  session.await_participants({Role::Solid, Role::Fluid});

  // Both answer Finalize with an Ack of the same sequence number; the solid's heartbeat
  // connection sends one more Heartbeat after its Ack, as an exiting process's thread may. The
  // fluid answers only once the session has seen that heartbeat (or after 5 s): the session's
  // probe, which runs on its own thread at every pass of its wait loop, raises a flag when it
  // has counted it. So the late heartbeat is read while the session waits for the fluid, on any
  // machine load (a fixed sleep for ZeroMQ to queue it failed under load, 2026-12-18).
  std::atomic<bool> solid_done = false, late_seen = false;
  session.set_probe([&](const std::string&) {
    if (session.late_frames_ignored() > 0) late_seen = true;
  });
  auto serve = [](DealerChannel& main, DealerChannel* beat_after, std::atomic<bool>* done, std::atomic<bool>* wait_for) {
    for (int tries = 0; tries < 200; ++tries) {
      const auto m = main.receive(std::chrono::milliseconds(25));
      if (!m || !std::holds_alternative<protocol::Finalize>(m->body)) continue;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (wait_for && !*wait_for && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      main.send(Message{m->seq, protocol::Ack{}});
      if (done) *done = true;
      if (beat_after) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        beat_after->send(Message{0, protocol::Heartbeat{"solid"}});
      }
      return;
    }
  };
  std::thread solid_thread(serve, std::ref(solid), &solid_beat, &solid_done, nullptr);
  RemoteParticipant(session, Role::Solid).finalize("done");
  session.forget(Role::Solid);
  solid_thread.join();
  std::thread fluid_thread(serve, std::ref(fluid), nullptr, nullptr, &late_seen);
  EXPECT_EQ(session.late_frames_ignored(), 0u) << "nothing is read between the two finalizes";
  EXPECT_NO_THROW(RemoteParticipant(session, Role::Fluid).finalize("done"));
  fluid_thread.join();
  EXPECT_TRUE(solid_done);
  // The late heartbeat arrived while the session waited for the fluid's Ack and was dropped,
  // exactly once — and the fluid's Finalize still succeeded. Without this check the test would
  // pass as well if the heartbeat had never arrived.
  EXPECT_TRUE(late_seen) << "the late heartbeat did not reach the session within 5 s";
  EXPECT_EQ(session.late_frames_ignored(), 1u);
}

}  // namespace
}  // namespace hydrofrac::coupler
