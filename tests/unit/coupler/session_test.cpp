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
  // connection sends one more Heartbeat after its Ack, as an exiting process's thread may.
  std::atomic<bool> solid_done = false;
  auto serve = [](DealerChannel& main, DealerChannel* beat_after, std::atomic<bool>* done) {
    for (int tries = 0; tries < 200; ++tries) {
      const auto m = main.receive(std::chrono::milliseconds(25));
      if (!m || !std::holds_alternative<protocol::Finalize>(m->body)) continue;
      main.send(Message{m->seq, protocol::Ack{}});
      if (done) *done = true;
      if (beat_after) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        beat_after->send(Message{0, protocol::Heartbeat{"solid"}});
      }
      return;
    }
  };
  std::thread solid_thread(serve, std::ref(solid), &solid_beat, &solid_done);
  RemoteParticipant(session, Role::Solid).finalize("done");
  session.forget(Role::Solid);
  solid_thread.join();
  // The late heartbeat is in flight; 200 ms lets ZeroMQ's I/O thread queue it at the router even
  // on a loaded machine.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::thread fluid_thread(serve, std::ref(fluid), nullptr, nullptr);
  EXPECT_EQ(session.late_frames_ignored(), 0u) << "nothing is read between the two finalizes";
  EXPECT_NO_THROW(RemoteParticipant(session, Role::Fluid).finalize("done"));
  fluid_thread.join();
  EXPECT_TRUE(solid_done);
  // The race happened: the late heartbeat was queued before the fluid's Finalize went out, so
  // the session read it while it waited for the fluid's Ack — and dropped it. Without this
  // check the test would pass as well if the heartbeat had never arrived.
  EXPECT_EQ(session.late_frames_ignored(), 1u);
}

}  // namespace
}  // namespace hydrofrac::coupler
