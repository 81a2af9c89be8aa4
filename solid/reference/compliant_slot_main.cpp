// hydrofrac-compliant-slot: the reference solid participant (see compliant_slot.hpp).
#include "hydrofrac/messages/participant_runtime.hpp"
#include "solid/reference/compliant_slot.hpp"

int main(int argc, char** argv) {
  return hydrofrac::protocol::participant_main(
      argc, argv, "hydrofrac reference solid: a compliant slot, w = w0 + c_w p",
      [] { return std::make_unique<hydrofrac::reference::CompliantSlot>(); });
}
