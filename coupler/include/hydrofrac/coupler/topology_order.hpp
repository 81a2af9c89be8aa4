#pragma once
// A participant's wall-mesh topology_version never decreases (DESIGN §13): an insertion only
// adds elements. The one way back is a Restore, to the version its Checkpoint saw. Kept per
// participant by RemoteParticipant; throws PeerError naming the participant, the step and
// both versions.
#include <cstdint>
#include <map>
#include <string>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::coupler {

class TopologyOrder {
 public:
  void check(const protocol::AdvanceResult& result, const std::string& participant, std::uint64_t step);
  void checkpoint(std::uint32_t id) { saved_[id] = version_; }
  void restore(std::uint32_t id) {
    if (auto it = saved_.find(id); it != saved_.end()) version_ = it->second;
  }

 private:
  std::uint64_t version_ = 0;
  std::map<std::uint32_t, std::uint64_t> saved_;
};

}  // namespace hydrofrac::coupler
