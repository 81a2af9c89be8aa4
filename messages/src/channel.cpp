#include "hydrofrac/messages/channel.hpp"

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

namespace {
// Linger briefly on close so a final Finalize or Error still leaves, but never hang on a
// peer that is gone.
constexpr int kLingerMs = 500;
}  // namespace

RouterChannel::RouterChannel(const std::string& endpoint, std::int64_t max_message_bytes)
    : context_(1), socket_(context_, zmq::socket_type::router) {
  socket_.set(zmq::sockopt::linger, kLingerMs);
  if (max_message_bytes > 0) socket_.set(zmq::sockopt::maxmsgsize, max_message_bytes);
  // A send to a routing id that is not connected fails instead of being dropped silently:
  // that is how a vanished peer is noticed on send.
  socket_.set(zmq::sockopt::router_mandatory, 1);
  try {
    socket_.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw TransportError("cannot bind the coupler endpoint '" + endpoint + "': " + e.what() +
                         " (check the address, the port, or that the ipc path's folder exists)");
  }
  endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
}

bool RouterChannel::send(const std::string& peer, std::span<const std::uint8_t> bytes) {
  try {
    auto sent = socket_.send(zmq::buffer(peer), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    if (!sent) return false;
    sent = socket_.send(zmq::const_buffer(bytes.data(), bytes.size()), zmq::send_flags::dontwait);
    return sent.has_value();
  } catch (const zmq::error_t& e) {
    if (e.num() == EHOSTUNREACH) return false;
    throw TransportError(std::string("send failed: ") + e.what());
  }
}


std::optional<RawIncoming> RouterChannel::receive(std::chrono::milliseconds timeout) {
  zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout) == 0) return std::nullopt;
  zmq::message_t id;
  (void)socket_.recv(id, zmq::recv_flags::none);
  RawIncoming in{id.to_string(), {}};
  // A DEALER sends exactly one frame; anything else is drained and passed on empty so the
  // caller reports it as a malformed message from that peer.
  int frames = 0;
  while (socket_.get(zmq::sockopt::rcvmore)) {
    zmq::message_t part;
    (void)socket_.recv(part, zmq::recv_flags::none);
    if (++frames == 1) in.frame = std::move(part);
  }
  if (frames != 1) in.frame.rebuild(static_cast<std::size_t>(0));
  return in;
}

DealerChannel::DealerChannel(zmq::context_t& context, const std::string& endpoint)
    : socket_(context, zmq::socket_type::dealer) {
  socket_.set(zmq::sockopt::linger, kLingerMs);
  try {
    socket_.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw TransportError("cannot connect to the coupler at '" + endpoint + "': " + e.what());
  }
}

void DealerChannel::send(const Message& message) {
  const auto bytes = encoder_.encode(message);
  socket_.send(zmq::const_buffer(bytes.data(), bytes.size()), zmq::send_flags::none);
}

std::optional<Message> DealerChannel::receive(std::chrono::milliseconds timeout) {
  zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout) == 0) return std::nullopt;
  zmq::message_t payload;
  (void)socket_.recv(payload, zmq::recv_flags::none);
  return decode({static_cast<const std::uint8_t*>(payload.data()), payload.size()});
}

}  // namespace hydrofrac::protocol
