// hydrofrac-solid: the FEM / dynamic relaxation / extrinsic PPR solid as a participant process.
#include "hydrofrac/messages/participant_runtime.hpp"
#include "hydrofrac/solid/solid_participant.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac solid: T3 finite elements, dynamic relaxation, extrinsic PPR cohesive fracture",
      [] { return std::make_unique<hydrofrac::solid::SolidParticipant>(); });
}
