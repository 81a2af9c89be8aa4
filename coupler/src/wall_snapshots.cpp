#include "hydrofrac/coupler/wall_snapshots.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

namespace hydrofrac::coupler {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

template <class T>
void write_array(hid_t group, const char* name, hid_t type, const std::vector<T>& data, hsize_t columns) {
  const hsize_t dims[2] = {columns ? data.size() / columns : data.size(), columns};
  hid_t space = H5Screate_simple(columns ? 2 : 1, dims, nullptr);
  hid_t ds = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = data.empty() ? 0 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(ds);
  H5Sclose(space);
  check(status, std::string("writing ") + name);
}

void write_scalar_attribute(hid_t object, const char* name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(object, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attr);
  H5Sclose(space);
  check(status, std::string("writing attribute ") + name);
}

}  // namespace

WallSnapshots::WallSnapshots(hid_t file, const std::string& h5_path) : file_(file) {
  const std::filesystem::path p(h5_path);
  h5_name_ = p.filename().string();
  xdmf_path_ = (p.parent_path() / (p.stem().string() + ".xdmf")).string();
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(file_, "fields/walls", lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) throw std::runtime_error("HDF5: creating /fields/walls failed");
  H5Gclose(g);
}

void WallSnapshots::write(double time_s, std::uint64_t step, const protocol::WallMesh& walls,
                          const protocol::WallLoads* loads) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", written_.size());
  const std::string group_path = std::string("fields/walls/") + name;
  hid_t g = H5Gcreate2(file_, group_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: creating /" + group_path + " failed");

  std::unordered_map<std::uint32_t, std::uint32_t> local;
  std::vector<double> xy, velocity;
  for (const protocol::WallNode& n : walls.nodes) {
    local.emplace(n.id, static_cast<std::uint32_t>(local.size()));
    xy.insert(xy.end(), {n.x, n.y});
    velocity.insert(velocity.end(), {n.vx, n.vy});
  }
  // Loads that belong to another topology version than these walls are not matched up.
  const bool matched = loads && loads->segments.size() == walls.segments.size();
  std::vector<std::int64_t> segments, element, side;
  std::vector<double> pressure, wetted;
  for (std::size_t s = 0; s < walls.segments.size(); ++s) {
    const protocol::WallSegment& seg = walls.segments[s];
    segments.insert(segments.end(), {local.at(seg.n1), local.at(seg.n2)});
    element.push_back(seg.element);
    side.push_back(seg.side);
    pressure.push_back(matched ? loads->segments[s].pressure_pa : 0.0);
    wetted.push_back(matched && loads->segments[s].wetted ? 1.0 : 0.0);
  }
  write_array(g, "xy", H5T_NATIVE_DOUBLE, xy, 2);
  write_array(g, "velocity", H5T_NATIVE_DOUBLE, velocity, 2);
  write_array(g, "segments", H5T_NATIVE_INT64, segments, 2);
  write_array(g, "element", H5T_NATIVE_INT64, element, 0);
  write_array(g, "side", H5T_NATIVE_INT64, side, 0);
  write_array(g, "pressure_pa", H5T_NATIVE_DOUBLE, pressure, 0);
  write_array(g, "wetted", H5T_NATIVE_DOUBLE, wetted, 0);
  write_scalar_attribute(g, "time_s", time_s);
  write_scalar_attribute(g, "step", static_cast<double>(step));
  H5Gclose(g);
  written_.push_back({group_path, time_s, walls.nodes.size(), walls.segments.size()});
  write_xdmf();
}

void WallSnapshots::write_xdmf() const {
  // XDMF 3 (ParaView's "XDMF Reader"): 2-D positions as XY, segments as a Polyline topology.
  const std::string tmp = xdmf_path_ + ".tmp";
  {
    std::ofstream out(tmp);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"walls\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Entry& e : written_) {
      const std::string at = h5_name_ + ":/" + e.group;
      out << "  <Grid Name=\"" << e.group << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << e.time_s << "\"/>\n"
          << "    <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << e.segments << "\">\n"
          << "      <DataItem Dimensions=\"" << e.segments << " 2\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
          << at << "/segments</DataItem>\n    </Topology>\n"
          << "    <Geometry GeometryType=\"XY\">\n"
          << "      <DataItem Dimensions=\"" << e.nodes << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
          << at << "/xy</DataItem>\n    </Geometry>\n";
      for (const char* name : {"pressure_pa", "wetted", "element"})
        out << "    <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
            << "      <DataItem Dimensions=\"" << e.segments << "\" NumberType=\""
            << (std::string(name) == "element" ? "Int" : "Float") << "\" Precision=\"8\" Format=\"HDF\">" << at << "/"
            << name << "</DataItem>\n    </Attribute>\n";
      out << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
          << "      <DataItem Dimensions=\"" << e.nodes << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
          << at << "/velocity</DataItem>\n    </Attribute>\n  </Grid>\n";
    }
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, xdmf_path_);
}

}  // namespace hydrofrac::coupler
