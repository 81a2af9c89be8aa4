// libFuzzer harness: the restart-file reader (protocol::StateReader) and every accessor on
// every entry it finds. The input gets a valid checksum appended, so that the fuzzer reaches
// the records behind it; any byte string must then read or be refused with an exception —
// never crash, allocate without bound or trip a sanitizer. scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "hydrofrac/messages/state_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  const std::uint64_t sum = hydrofrac::protocol::state_file_checksum(bytes);
  bytes.resize(size + 8);
  std::memcpy(bytes.data() + size, &sum, 8);
  try {
    const hydrofrac::protocol::StateReader r(bytes, "fuzz input");
    // Keys of the kinds the solvers read; unknown keys are refused by name.
    for (const char* key : {"solid/u", "fluid/populations", "scheme/walls", "run/columns", "run/step", "ids"}) {
      if (!r.has(key)) continue;
      for (int kind = 0; kind < 5; ++kind) {
        try {
          if (kind == 0) (void)r.doubles(key);
          if (kind == 1) (void)r.integers(key);
          if (kind == 2) (void)r.text(key);
          if (kind == 3) (void)r.interface_data(key);
          if (kind == 4) (void)r.scalar(key);
        } catch (const std::exception&) {
        }
      }
    }
  } catch (const std::exception&) {
  }
  return 0;
}
