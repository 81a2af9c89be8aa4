#include "hydrofrac/output/xdmf.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::output {

namespace {

std::string data_item(const std::string& h5_name, const XdmfArray& a) {
  std::ostringstream os;
  os << "<DataItem Dimensions=\"" << a.rows;
  if (a.columns) os << " " << a.columns;
  if (a.components) os << " " << a.components;
  os << "\" NumberType=\"" << (a.integer ? "Int" : "Float") << "\" Precision=\"" << a.precision << "\" Format=\"HDF\">" << h5_name << ":/"
     << a.dataset << "</DataItem>";
  return os.str();
}

}  // namespace

std::string xdmf_cells(const std::string& h5_name, const char* topology_type, const XdmfArray& cells) {
  std::ostringstream os;
  os << "<Topology TopologyType=\"" << topology_type << "\" NumberOfElements=\"" << cells.rows << "\""
     << (std::string(topology_type) == "Polyline" ? " NodesPerElement=\"2\"" : "") << ">\n      "
     << data_item(h5_name, cells) << "\n    </Topology>";
  return os.str();
}

std::string xdmf_xy(const std::string& h5_name, const XdmfArray& xy) {
  return "<Geometry GeometryType=\"XY\">\n      " + data_item(h5_name, xy) + "\n    </Geometry>";
}

std::string xdmf_lattice_topology(std::size_t nx, std::size_t ny) {
  // Node counts, slowest first (y, x).
  return "<Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"" + std::to_string(ny + 1) + " " +
         std::to_string(nx + 1) + "\"/>";
}

std::string xdmf_lattice_geometry(double x0, double y0, double dx) {
  std::ostringstream os;
  os.precision(17);
  os << "<Geometry GeometryType=\"ORIGIN_DXDY\">\n      <DataItem Dimensions=\"2\" Format=\"XML\">" << y0 << " " << x0
     << "</DataItem>\n      <DataItem Dimensions=\"2\" Format=\"XML\">" << dx << " " << dx
     << "</DataItem>\n    </Geometry>";
  return os.str();
}

void write_xdmf(const std::string& path, const std::string& h5_name, const std::vector<XdmfCollection>& collections) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out.precision(17);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
    for (const XdmfCollection& c : collections) {
      out << "<Grid Name=\"" << c.name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const XdmfGrid& g : c.grids) {
        out << "  <Grid Name=\"" << g.name << "\" GridType=\"Uniform\">\n    <Time Value=\"" << g.time_s << "\"/>\n    "
            << g.topology << "\n    " << g.geometry << "\n";
        for (const XdmfArray& a : g.attributes)
          out << "    <Attribute Name=\"" << a.name << "\" AttributeType=\"" << (a.vector ? "Vector" : "Scalar")
              << "\" Center=\"" << (a.on_cells ? "Cell" : "Node") << "\">\n      " << data_item(h5_name, a)
              << "\n    </Attribute>\n";
        out << "  </Grid>\n";
      }
      out << "</Grid>\n";
    }
    out << "</Domain>\n</Xdmf>\n";
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace hydrofrac::output
