// libFuzzer harness: the envelope decoder and verifier, and the semantic validation behind it
// (protocol::decode). Any byte string must decode or be refused with a ProtocolError — never
// crash, read out of bounds or trip a sanitizer. scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hydrofrac::protocol::Message m = hydrofrac::protocol::decode({data, size});
    // What decodes must encode again (the coupler forwards interface data).
    hydrofrac::protocol::Encoder encoder;
    (void)encoder.encode(m);
  } catch (const hydrofrac::protocol::ProtocolError&) {
  }
  return 0;
}
