#include "hydrofrac/messages/channel.hpp"

#include <cstdio>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

namespace {
// Linger briefly on close so a final Finalize or Error still leaves, but never hang on a
// peer that is gone.
constexpr int kLingerMs = 500;
}  // namespace

ZapHandler::ZapHandler(zmq::context_t& context, std::map<std::string, std::string> authorized) {
  for (const auto& [name, key] : authorized) by_key_[key] = name;
  // The handler's socket must be bound before the first handshake: bind here, serve there.
  auto socket = std::make_shared<zmq::socket_t>(context, zmq::socket_type::rep);
  socket->set(zmq::sockopt::linger, 0);
  socket->bind("inproc://zeromq.zap.01");
  thread_ = std::thread([this, socket] { serve(*socket); });
}

ZapHandler::~ZapHandler() {
  stop_ = true;
  thread_.join();
}

void ZapHandler::serve(zmq::socket_t& socket) {
  while (!stop_) {
    zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(100)) == 0) continue;
    // Request: version, request id, domain, address, identity, mechanism, credentials...
    std::vector<zmq::message_t> frames;
    do {
      frames.emplace_back();
      (void)socket.recv(frames.back(), zmq::recv_flags::none);
    } while (socket.get(zmq::sockopt::rcvmore));
    std::string status = "400", text = "not a CURVE handshake", user;
    const std::string address = frames.size() > 3 ? frames[3].to_string() : "?";
    if (frames.size() >= 7 && frames[5].to_string() == "CURVE" && frames[6].size() == 32) {
      char z85[41] = {};
      zmq_z85_encode(z85, static_cast<const std::uint8_t*>(frames[6].data()), 32);
      auto it = by_key_.find(z85);
      if (it != by_key_.end()) {
        status = "200", text = "OK", user = it->second;
      } else {
        text = "public key not authorized";
        std::fprintf(stderr, "[coupler] refused a CURVE connection from %s: its public key %s is not in the authorized keys\n",
                     address.c_str(), z85);
      }
    }
    const std::string version = frames.empty() ? "1.0" : frames[0].to_string();
    const std::string request_id = frames.size() > 1 ? frames[1].to_string() : "";
    socket.send(zmq::buffer(version), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(request_id), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(status), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(text), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(user), zmq::send_flags::sndmore);
    socket.send(zmq::str_buffer(""), zmq::send_flags::none);
  }
}

RouterChannel::RouterChannel(const std::string& endpoint, std::int64_t max_message_bytes,
                             const std::optional<CurveServerOptions>& curve)
    : context_(1),
      zap_(curve ? std::make_unique<ZapHandler>(context_, curve->authorized) : nullptr),
      socket_(context_, zmq::socket_type::router) {
  socket_.set(zmq::sockopt::linger, kLingerMs);
  if (curve) {
    socket_.set(zmq::sockopt::curve_server, 1);
    socket_.set(zmq::sockopt::curve_secretkey, curve->keys.secret_z85);
    socket_.set(zmq::sockopt::zap_domain, "hydrofrac");
  }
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

DealerChannel::DealerChannel(zmq::context_t& context, const std::string& endpoint,
                             const std::optional<CurveClientOptions>& curve, int send_timeout_ms)
    : socket_(context, zmq::socket_type::dealer), send_timeout_ms_(send_timeout_ms) {
  socket_.set(zmq::sockopt::linger, kLingerMs);
  socket_.set(zmq::sockopt::sndtimeo, send_timeout_ms);
  if (curve) {
    socket_.set(zmq::sockopt::curve_serverkey, curve->server_public_z85);
    socket_.set(zmq::sockopt::curve_publickey, curve->keys.public_z85);
    socket_.set(zmq::sockopt::curve_secretkey, curve->keys.secret_z85);
  }
  try {
    socket_.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw TransportError("cannot connect to the coupler at '" + endpoint + "': " + e.what());
  }
}

void DealerChannel::send(const Message& message) {
  const auto bytes = encoder_.encode(message);
  // A DEALER blocks on send until a connection is up; one that never comes (a refused CURVE
  // handshake, a coupler that is not there) must not hang the process.
  if (!socket_.send(zmq::const_buffer(bytes.data(), bytes.size()), zmq::send_flags::none))
    throw TransportError("could not send " + std::string(body_name(message.body)) + " to the coupler within " +
                         std::to_string(send_timeout_ms_ / 1000.0) +
                         " s: it is not reachable at that address, or it refused this participant's connection "
                         "(a CURVE key it does not list, or CURVE on one side only)");
}

std::optional<Message> DealerChannel::receive(std::chrono::milliseconds timeout) {
  zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout) == 0) return std::nullopt;
  zmq::message_t payload;
  (void)socket_.recv(payload, zmq::recv_flags::none);
  return decode({static_cast<const std::uint8_t*>(payload.data()), payload.size()});
}

}  // namespace hydrofrac::protocol
