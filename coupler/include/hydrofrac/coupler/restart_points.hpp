#pragma once
// Restart points of a run (run.restart_interval_s; docs/reliability.md, "Restart"). Beside
// the result file R.h5 a folder R.restart/ holds
//
//   coupler.state          the coupler's state at the last complete restart point: schedule,
//                          history length, the scheme's and the monitor's memory, and the
//                          path of each participant's file. Written last and atomically, so
//                          its presence marks a complete point.
//   <role>.<step>.state    each participant's whole state at that point, written by the
//                          participant where it runs (on its own machine when it runs
//                          elsewhere, under the same path).
//
// A point is written between windows: every participant writes its file, the result file is
// flushed, then coupler.state is replaced; the participant files of the point before are
// removed after that (those on this machine).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

class RestartPoints {
 public:
  explicit RestartPoints(const std::string& result_path);

  const std::string& folder() const { return folder_; }
  std::string coupler_path() const { return folder_ + "/coupler.state"; }
  std::string participant_path(protocol::Role role, std::uint64_t step) const;

  // Completes a point: adds the participant files to `coupler_state`, writes it, and removes
  // the files of the previous point.
  void commit(protocol::StateWriter& coupler_state, const std::map<protocol::Role, std::string>& participant_files);

  // The last complete point; throws naming the file when there is none or it is unreadable.
  protocol::StateReader last() const;
  // The participant files a point lists (to read them back, and to remove them once a newer
  // point is complete).
  static std::map<protocol::Role, std::string> participant_files(const protocol::StateReader& point);
  void continue_after(const protocol::StateReader& point) { previous_ = participant_files(point); }

 private:
  std::string result_path_;
  std::string folder_;
  std::map<protocol::Role, std::string> previous_;
};

}  // namespace hydrofrac::coupler
