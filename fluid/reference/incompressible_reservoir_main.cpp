// hydrofrac-incompressible-reservoir: the reference incompressible fluid under volume control
// (see incompressible_reservoir.hpp).
#include "fluid/reference/incompressible_reservoir.hpp"
#include "hydrofrac/messages/participant_runtime.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac reference fluid: incompressible, volume-controlled (V = V0 + Q t or a volume history)",
      [] { return std::make_unique<hydrofrac::reference::IncompressibleReservoir>(); });
}
