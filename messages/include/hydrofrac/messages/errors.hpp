#pragma once
// Exceptions raised by the protocol layer. Each carries a message a user can act on; they
// are caught at the process boundary (the mains), never inside the solvers.
#include <stdexcept>
#include <string>

namespace hydrofrac::protocol {

// A buffer that fails verification, a wrong protocol version, an unexpected message type.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A peer that stopped answering, exited, never connected, or reported an Error.
class PeerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Socket-level failure (bad endpoint, address in use).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydrofrac::protocol
