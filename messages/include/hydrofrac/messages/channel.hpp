#pragma once
// The transport under the protocol: one ZeroMQ frame per message.
//
//   coupler:      RouterChannel binds one endpoint (ipc://path or tcp://host:port, port * = any)
//   participant:  DealerChannel connects to it; ZeroMQ gives each connection a routing id.
//
// Channels move bytes and decode nothing themselves: RouterChannel hands back the raw frame
// with the routing id of the connection it came from, so the caller can name the peer in
// any decoding error. Every receive takes a timeout; nothing here blocks forever.
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

struct RawIncoming {
  std::string peer;       // routing id of the connection
  zmq::message_t frame;   // one envelope, not yet verified (empty if the peer sent several frames)
  std::span<const std::uint8_t> bytes() const {
    return {static_cast<const std::uint8_t*>(frame.data()), frame.size()};
  }
};

class RouterChannel {
 public:
  // Binds `endpoint`; "tcp://127.0.0.1:*" picks a free port. Throws TransportError.
  // `max_message_bytes` > 0 sets ZMQ_MAXMSGSIZE: a peer that sends a larger frame is
  // disconnected by ZeroMQ before the frame is read (nothing is allocated for it).
  explicit RouterChannel(const std::string& endpoint, std::int64_t max_message_bytes = 0);
  RouterChannel(const RouterChannel&) = delete;
  RouterChannel& operator=(const RouterChannel&) = delete;

  // The endpoint actually bound (with the real port), to hand to participants.
  const std::string& endpoint() const { return endpoint_; }

  // Sends to a connected peer. Returns false if the peer is gone (not connected any more).
  bool send(const std::string& peer, std::span<const std::uint8_t> bytes);
  bool send(const std::string& peer, const Message& message) { return send(peer, encoder_.encode(message)); }

  // Next frame from any peer, or nullopt after `timeout`.
  std::optional<RawIncoming> receive(std::chrono::milliseconds timeout);

 private:
  zmq::context_t context_;
  zmq::socket_t socket_;
  std::string endpoint_;
  Encoder encoder_;
};

class DealerChannel {
 public:
  // Connects (ZeroMQ connects in the background; the first send is queued until it is up).
  DealerChannel(zmq::context_t& context, const std::string& endpoint);

  void send(const Message& message);
  // Next decoded message, or nullopt after `timeout`. Throws ProtocolError on a bad buffer.
  std::optional<Message> receive(std::chrono::milliseconds timeout);

 private:
  zmq::socket_t socket_;
  Encoder encoder_;
};

}  // namespace hydrofrac::protocol
