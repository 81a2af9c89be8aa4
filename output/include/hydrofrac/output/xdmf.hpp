#pragma once
// XDMF 3 text for a temporal collection of grids whose arrays live in an HDF5 file beside the
// XDMF (referred to by file name, so the pair can be moved together). ParaView opens it with
// its XDMF reader.
#include <cstddef>
#include <string>
#include <vector>

namespace hydrofrac::output {

struct XdmfArray {
  std::string name;      // attribute name shown in ParaView (unused for topology / geometry)
  std::string dataset;   // path inside the HDF5 file
  std::size_t rows = 0, columns = 0;  // columns 0: 1-D
  std::size_t components = 0;         // a third dimension (lattice vectors: rows x columns x 2)
  bool integer = false;
  bool vector = false;   // a 2-component node vector (written as a vector attribute)
  bool on_cells = true;  // cell or node attribute
  int precision = 8;     // bytes per number (4: 32-bit floats)
};

struct XdmfGrid {
  std::string name;
  double time_s = 0;
  std::string topology;          // XML of the <Topology> element (see the helpers below)
  std::string geometry;          // XML of the <Geometry> element
  std::vector<XdmfArray> attributes;
};

// An unstructured grid: `cells` rows of `nodes_per_cell` node indices, 2-D node positions.
std::string xdmf_cells(const std::string& h5_name, const char* topology_type, const XdmfArray& cells);
std::string xdmf_xy(const std::string& h5_name, const XdmfArray& xy);
// A uniform 2-D lattice of nx x ny cells of size dx with its lower-left corner at (x0, y0);
// attributes are cell-centred, stored row by row (y slowest).
std::string xdmf_lattice_topology(std::size_t nx, std::size_t ny);
std::string xdmf_lattice_geometry(double x0, double y0, double dx);

struct XdmfCollection {
  std::string name;
  std::vector<XdmfGrid> grids;  // one per output time
};

// Writes (atomically: a temporary file, then rename) the temporal collections to `path`.
void write_xdmf(const std::string& path, const std::string& h5_name, const std::vector<XdmfCollection>& collections);
inline void write_xdmf(const std::string& path, const std::string& h5_name, const std::string& collection,
                       const std::vector<XdmfGrid>& grids) {
  write_xdmf(path, h5_name, {XdmfCollection{collection, grids}});
}

}  // namespace hydrofrac::output
