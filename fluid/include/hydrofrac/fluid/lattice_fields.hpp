#pragma once
// The fluid's field snapshots, into its own HDF5 file (Configure.fields_path) with an XDMF
// beside it: the whole lattice window as a uniform grid of cells, in physical units.
//
//   /fields/<n>/pressure_pa       (ny x nx) 0 in wall cells
//   /fields/<n>/velocity_m_per_s  (ny x nx x 2)
//   /fields/<n>/solid_fraction    (ny x nx)
//   attribute time_s on each group; root attributes x0_m, y0_m, dx_m, nx, ny
//
// 32-bit floats, deflate-compressed (most of a window is wall). Rewritten XDMF after every
// snapshot.
#include <string>
#include <vector>

#include "hydrofrac/fluid/lattice.hpp"
#include "hydrofrac/fluid/lattice_units.hpp"
#include "hydrofrac/fluid/wall_rasterizer.hpp"
#include "hydrofrac/output/h5_arrays.hpp"
#include "hydrofrac/output/xdmf.hpp"

namespace hydrofrac::fluid {

class LatticeFields {
 public:
  LatticeFields(const std::string& h5_path, const Window& window, const LatticeUnits& units);
  void write(double time_s, const Lattice& lattice);

 private:
  output::H5File file_;
  Window window_;
  LatticeUnits units_;
  std::string h5_name_, xdmf_path_;
  std::vector<output::XdmfGrid> grids_;
};

}  // namespace hydrofrac::fluid
