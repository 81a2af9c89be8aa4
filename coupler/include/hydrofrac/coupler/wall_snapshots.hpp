#pragma once
// The crack as the participants exchanged it, at output intervals, into the run's HDF5 file:
//
//   /fields/walls/<n>/xy           (N x 2) wall node positions [m]
//   /fields/walls/<n>/velocity     (N x 2) wall node velocities [m/s]
//   /fields/walls/<n>/segments     (M x 2) node indices into xy (fluid on the left of 1 -> 2)
//   /fields/walls/<n>/element      (M)     interface element of each segment
//   /fields/walls/<n>/side         (M)     which face of it (0, 1)
//   /fields/walls/<n>/pressure_pa  (M)     fluid pressure on the segment (0 where dry)
//   /fields/walls/<n>/wetted       (M)     1 where the fluid wets the segment
//   attributes time_s, step on each group
//
// and an XDMF file beside it (a temporal collection of polylines, cell attributes pressure
// and wetted, node attribute velocity) that ParaView opens. The XDMF is rewritten after every
// snapshot, so a run that fails still leaves one that lists what was written.
#include <hdf5.h>

#include <string>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

class WallSnapshots {
 public:
  // `file` is the run file's open HDF5 handle; `h5_path` its path (the XDMF goes beside it).
  WallSnapshots(hid_t file, const std::string& h5_path);
  // Continues the snapshots of a restart point (save()): the ones the stopped run wrote after
  // it are removed from the file.
  WallSnapshots(hid_t file, const std::string& h5_path, const protocol::StateReader& r);
  void save(protocol::StateWriter& w) const;

  // Writes one snapshot; `loads` may be null (no fluid, or before the first fluid step).
  void write(double time_s, std::uint64_t step, const protocol::WallMesh& walls, const protocol::WallLoads* loads);

  std::size_t count() const { return written_.size(); }
  const std::string& xdmf_path() const { return xdmf_path_; }

 private:
  struct Entry {
    std::string group;
    double time_s;
    std::size_t nodes, segments;
  };
  void set_paths(const std::string& h5_path);  // h5_name_ and xdmf_path_, beside the file
  void write_xdmf() const;
  static std::string group_name(std::size_t index);

  hid_t file_;
  std::string h5_name_;  // file name only: the XDMF refers to it relative to itself
  std::string xdmf_path_;
  std::vector<Entry> written_;
};

}  // namespace hydrofrac::coupler
