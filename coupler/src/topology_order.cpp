#include "hydrofrac/coupler/topology_order.hpp"

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::coupler {

void TopologyOrder::check(const protocol::AdvanceResult& result, const std::string& participant, std::uint64_t step) {
  if (!result.output.wall_mesh) return;
  const std::uint64_t v = result.output.wall_mesh->topology_version;
  if (v < version_)
    throw protocol::PeerError("participant '" + participant + "' answered Advance of step " + std::to_string(step) +
                              " with wall_mesh.topology_version = " + std::to_string(v) + ", below its last one (" +
                              std::to_string(version_) + "): a topology version never decreases except by a Restore");
  version_ = v;
}

}  // namespace hydrofrac::coupler
