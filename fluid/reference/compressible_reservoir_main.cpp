// hydrofrac-compressible-reservoir: the reference fluid participant (see compressible_reservoir.hpp).
#include "fluid/reference/compressible_reservoir.hpp"
#include "hydrofrac/messages/participant_runtime.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac reference fluid: a compressible reservoir, dp/dt = K (Q - dV/dt) / V",
      [] { return std::make_unique<hydrofrac::reference::CompressibleReservoir>(); });
}
