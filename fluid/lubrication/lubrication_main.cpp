// hydrofrac-lubrication: cubic-law flow on the crack network (see lubrication_fluid.hpp).
#include "fluid/lubrication/lubrication_fluid.hpp"
#include "hydrofrac/messages/participant_runtime.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac lubrication fluid: compressible cubic-law flow along the crack network",
      [] { return std::make_unique<hydrofrac::lubrication::LubricationFluid>(); });
}
