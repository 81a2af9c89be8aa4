// hydrofrac-fluid: the D2Q9 He-Luo lattice Boltzmann fluid with partially saturated walls, as a
// participant process.
#include "hydrofrac/fluid/fluid_participant.hpp"
#include "hydrofrac/messages/participant_runtime.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac fluid: D2Q9 lattice Boltzmann (He-Luo), partially saturated moving walls",
      [] { return std::make_unique<hydrofrac::fluid::FluidParticipant>(); });
}
