#pragma once
// The transport under the protocol: one ZeroMQ frame per message.
//
//   coupler:      RouterChannel binds one endpoint (ipc://path or tcp://host:port, port * = any)
//   participant:  DealerChannel connects to it; ZeroMQ gives each connection a routing id.
//
// Channels move bytes and decode nothing themselves: RouterChannel hands back the raw frame
// with the routing id of the connection it came from, so the caller can name the peer in
// any decoding error. Every receive takes a timeout; nothing here blocks forever.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <thread>
#include <span>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/curve_keys.hpp"
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

struct RawIncoming {
  std::string peer;       // routing id of the connection
  zmq::message_t frame;   // one envelope, not yet verified (empty if the peer sent several frames)
  std::span<const std::uint8_t> bytes() const {
    return {static_cast<const std::uint8_t*>(frame.data()), frame.size()};
  }
};

// CURVE on the coupler's side: its key pair, and who may join (name -> public key).
struct CurveServerOptions {
  CurveKeyPair keys;
  std::map<std::string, std::string> authorized;
};

// CURVE on a participant's side: its key pair and the coupler's public key.
struct CurveClientOptions {
  CurveKeyPair keys;
  std::string server_public_z85;
};

// ZeroMQ's authentication protocol (ZAP, RFC 27) for the coupler's socket: a thread on the
// socket's context answers each CURVE handshake, accepting only the listed public keys, and
// logs every refusal with the peer's address.
class ZapHandler {
 public:
  ZapHandler(zmq::context_t& context, std::map<std::string, std::string> authorized);
  ~ZapHandler();
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;

 private:
  void serve(zmq::socket_t& socket);
  std::map<std::string, std::string> by_key_;  // public key -> name
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class RouterChannel {
 public:
  // Binds `endpoint`; "tcp://127.0.0.1:*" picks a free port. Throws TransportError.
  // `max_message_bytes` > 0 sets ZMQ_MAXMSGSIZE: a peer that sends a larger frame is
  // disconnected by ZeroMQ before the frame is read (nothing is allocated for it).
  // With `curve`, only peers whose public key is listed complete the handshake; the others
  // (and plaintext peers) never get a message through.
  explicit RouterChannel(const std::string& endpoint, std::int64_t max_message_bytes = 0,
                         const std::optional<CurveServerOptions>& curve = std::nullopt);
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
  std::unique_ptr<ZapHandler> zap_;  // before socket_: it must answer the socket's handshakes
  zmq::socket_t socket_;
  std::string endpoint_;
  Encoder encoder_;
};

class DealerChannel {
 public:
  // Connects (ZeroMQ connects in the background; the first send is queued until it is up).
  // A send that cannot be delivered within `send_timeout_ms` (no connection comes up) throws
  // TransportError.
  DealerChannel(zmq::context_t& context, const std::string& endpoint,
                const std::optional<CurveClientOptions>& curve = std::nullopt, int send_timeout_ms = 30000);

  void send(const Message& message);
  // Next decoded message, or nullopt after `timeout`. Throws ProtocolError on a bad buffer.
  std::optional<Message> receive(std::chrono::milliseconds timeout);

 private:
  zmq::socket_t socket_;
  Encoder encoder_;
  int send_timeout_ms_;
};

}  // namespace hydrofrac::protocol
