#include "hydrofrac/coupler/restart_points.hpp"

#include <filesystem>
#include <stdexcept>

namespace hydrofrac::coupler {

namespace fs = std::filesystem;

RestartPoints::RestartPoints(const std::string& result_path) : result_path_(result_path) {
  const fs::path p(result_path);
  folder_ = (p.parent_path() / (p.stem().string() + ".restart")).string();
}

std::string RestartPoints::participant_path(protocol::Role role, std::uint64_t step) const {
  return folder_ + "/" + std::string(protocol::to_string(role)) + "." + std::to_string(step) + ".state";
}

void RestartPoints::commit(protocol::StateWriter& coupler_state,
                           const std::map<protocol::Role, std::string>& participant_files) {
  for (const auto& [role, path] : participant_files)
    coupler_state.put_text("restart/participant/" + std::string(protocol::to_string(role)), path);
  std::error_code ec;
  fs::create_directories(folder_, ec);
  coupler_state.write(coupler_path());
  for (const auto& [role, path] : previous_) {
    auto now = participant_files.find(role);
    if (now == participant_files.end() || now->second != path) fs::remove(path, ec);
  }
  previous_ = participant_files;
}

protocol::StateReader RestartPoints::last() const {
  if (!fs::exists(coupler_path()))
    throw std::runtime_error("no restart point for '" + result_path_ + "': " + coupler_path() +
                             " does not exist (the run writes one every run.restart_interval_s of simulated time; "
                             "was it set, and did the run reach the first one?)");
  return protocol::StateReader(coupler_path());
}

std::map<protocol::Role, std::string> RestartPoints::participant_files(const protocol::StateReader& point) {
  std::map<protocol::Role, std::string> files;
  for (protocol::Role role : {protocol::Role::Solid, protocol::Role::Fluid}) {
    const std::string key = "restart/participant/" + std::string(protocol::to_string(role));
    if (point.has(key)) files[role] = point.text(key);
  }
  return files;
}

}  // namespace hydrofrac::coupler
