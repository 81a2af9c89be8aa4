#pragma once
// Encoding and decoding of protocol messages to and from FlatBuffers buffers.
#include <cstdint>
#include <span>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

// Serialises `message` into one buffer (one ZeroMQ frame) with the current protocol version.
std::vector<std::uint8_t> encode(const Message& message);

// Verifies `bytes` with the FlatBuffers verifier, checks the file identifier and the protocol
// version, and converts. Throws ProtocolError (never reads an unverified buffer).
Message decode(std::span<const std::uint8_t> bytes);

}  // namespace hydrofrac::protocol
