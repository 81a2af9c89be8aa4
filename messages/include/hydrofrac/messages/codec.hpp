#pragma once
// Encoding and decoding of protocol messages to and from FlatBuffers buffers.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

// Serialises messages with one reusable FlatBuffers builder, so that a stream of large
// messages (wall meshes of 1e5 nodes) costs no allocation and no page faults after the first.
class Encoder {
 public:
  Encoder();
  ~Encoder();
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;
  // The encoded buffer; valid until the next call. T is one of the Body alternatives; taking
  // it directly (not as a Body) spares a copy of a large wall mesh into a variant.
  template <class T>
  std::span<const std::uint8_t> encode(std::uint64_t seq, const T& body);
  std::span<const std::uint8_t> encode(std::uint64_t seq, const Body& body);
  std::span<const std::uint8_t> encode(const Message& message) { return encode(message.seq, message.body); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Serialises `message` into one buffer (one ZeroMQ frame) with the current protocol version.
std::vector<std::uint8_t> encode(const Message& message);

// Verifies `bytes` with the FlatBuffers verifier, checks the file identifier and the protocol
// version, converts, and checks the meaning (message_validation.hpp). Throws ProtocolError
// (never reads an unverified buffer, never returns a message that breaks a rule).
Message decode(std::span<const std::uint8_t> bytes);

}  // namespace hydrofrac::protocol
