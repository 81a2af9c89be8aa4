#pragma once
// The solid's field snapshots, into its own HDF5 file (Configure.fields_path) with an XDMF
// beside it:
//
//   /mesh/<v>/xy              (N x 2) reference node positions [m] (copies from duplication too)
//   /mesh/<v>/triangles       (T x 3) node indices;  material (T)   — per topology version v
//   /fields/<n>/displacement  (N x 2) [m];  stress_pa (T x 3) sxx syy sxy  (32-bit, compressed)
//   /fields/<n>/interfaces    (I x 2) face-0 end nodes of each interface element
//   /fields/<n>/opening_m, pressure_pa, failed, fracture_law   (I) per interface element
//   attribute time_s on each group
//
// Two temporal collections in the XDMF: the triangle mesh and the interface elements (drawn
// along their face 0). Rewritten after every snapshot, so a failed run keeps what was written.
#include <string>
#include <vector>

#include "hydrofrac/output/h5_arrays.hpp"
#include "hydrofrac/output/xdmf.hpp"
#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

class SolidFields {
 public:
  explicit SolidFields(const std::string& h5_path);
  void write(double time_s, const SolidModel& model);
  const std::string& xdmf_path() const { return xdmf_path_; }

 private:
  output::H5File file_;
  std::string h5_name_, xdmf_path_;
  std::vector<output::XdmfGrid> mesh_grids_, interface_grids_;
  std::string mesh_group_;         // the latest /mesh/<topology version>
  std::uint64_t mesh_version_ = 0;
};

}  // namespace hydrofrac::solid
