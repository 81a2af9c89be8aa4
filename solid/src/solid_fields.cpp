#include "hydrofrac/solid/solid_fields.hpp"

#include <cstdio>
#include <filesystem>

#include "hydrofrac/solid/interface_element.hpp"

namespace hydrofrac::solid {

using output::XdmfArray;

SolidFields::SolidFields(const std::string& h5_path) : file_(h5_path) {
  const std::filesystem::path p(h5_path);
  h5_name_ = p.filename().string();
  xdmf_path_ = (p.parent_path() / (p.stem().string() + ".xdmf")).string();
}

void SolidFields::write(double time_s, const SolidModel& m) {
  char name[32];
  std::snprintf(name, sizeof name, "fields/%06zu", mesh_grids_.size());
  const std::string group(name);
  const hid_t g = output::create_group(file_.handle(), group);

  const int n = m.mesh().node_count(), t = m.mesh().triangle_count();
  // The mesh (positions, triangles, materials) is written again only when the topology changed
  // (node duplication renumbers triangles); each snapshot refers to the latest one.
  if (mesh_group_.empty() || m.topology_version() != mesh_version_) {
    mesh_group_ = "mesh/" + std::to_string(m.topology_version());
    mesh_version_ = m.topology_version();
    const hid_t mg = output::create_group(file_.handle(), mesh_group_);
    std::vector<double> xy;
    for (int i = 0; i < n; ++i) xy.insert(xy.end(), {m.mesh().nodes[i].x(), m.mesh().nodes[i].y()});
    std::vector<std::int64_t> triangles, material;
    for (int k = 0; k < t; ++k) {
      for (int v : m.mesh().triangles[k]) triangles.push_back(v);
      material.push_back(m.mesh().material[k]);
    }
    output::write_array(mg, "xy", xy, 2);
    output::write_array(mg, "triangles", triangles, 3);
    output::write_array(mg, "material", material);
    H5Gclose(mg);
  }
  std::vector<float> displacement, stress;
  for (int i = 0; i < n; ++i)
    displacement.insert(displacement.end(), {static_cast<float>(m.u[2 * i]), static_cast<float>(m.u[2 * i + 1])});
  for (int k = 0; k < t; ++k) {
    const Eigen::Vector3d s = m.stress(k);
    stress.insert(stress.end(), {static_cast<float>(s[0]), static_cast<float>(s[1]), static_cast<float>(s[2])});
  }
  std::vector<std::int64_t> faces, failed, law;
  std::vector<double> opening, pressure;
  for (int i = 0; i < static_cast<int>(m.interfaces().size()); ++i) {
    const InterfaceElement& ie = m.interfaces()[i];
    const InterfaceNodes nodes = m.interface_nodes(i);
    faces.insert(faces.end(), {nodes.face0[0], nodes.face0[1]});
    std::array<Vec2, 4> d;
    const int ids[4] = {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]};
    for (int k = 0; k < 4; ++k) d[k] = Vec2(m.u[2 * ids[k]], m.u[2 * ids[k] + 1]);
    opening.push_back(mid_separation(ie.geometry, d)[0]);
    pressure.push_back(ie.pressure_pa);
    bool all_failed = true;
    for (const CohesiveHistory& h : ie.history) all_failed = all_failed && h.failed;
    failed.push_back(all_failed);
    law.push_back(m.facet_properties(ie.facet));
  }
  output::write_compressed_float(g, "displacement", displacement, {static_cast<hsize_t>(n), 2});
  output::write_compressed_float(g, "stress_pa", stress, {static_cast<hsize_t>(t), 3});
  output::write_array(g, "interfaces", faces, 2);
  output::write_array(g, "opening_m", opening);
  output::write_array(g, "pressure_pa", pressure);
  output::write_array(g, "failed", failed);
  output::write_array(g, "fracture_law", law);
  output::write_attribute(g, "time_s", time_s);
  H5Gclose(g);
  file_.flush();

  auto a = [&](const std::string& at, const char* array, std::size_t rows, std::size_t columns, bool integer,
               bool on_cells, int precision) {
    return XdmfArray{array,    at + "/" + array, rows, columns, 0, integer, columns == 2 || columns == 3,
                     on_cells, precision};
  };
  const std::size_t ni = m.interfaces().size();
  const auto xy = output::xdmf_xy(h5_name_, a(mesh_group_, "xy", n, 2, false, false, 8));
  // Stress as one 3-component array (sxx, syy, sxy): ParaView shows it as a vector.
  mesh_grids_.push_back({group, time_s,
                         output::xdmf_cells(h5_name_, "Triangle", a(mesh_group_, "triangles", t, 3, true, true, 8)), xy,
                         {a(group, "displacement", n, 2, false, false, 4), a(group, "stress_pa", t, 3, false, true, 4),
                          a(mesh_group_, "material", t, 0, true, true, 8)}});
  interface_grids_.push_back({group + "/interfaces", time_s,
                              output::xdmf_cells(h5_name_, "Polyline", a(group, "interfaces", ni, 2, true, true, 8)), xy,
                              {a(group, "opening_m", ni, 0, false, true, 8), a(group, "pressure_pa", ni, 0, false, true, 8),
                               a(group, "failed", ni, 0, true, true, 8), a(group, "fracture_law", ni, 0, true, true, 8)}});
  output::write_xdmf(xdmf_path_, h5_name_, {{"solid mesh", mesh_grids_}, {"interface elements", interface_grids_}});
}

}  // namespace hydrofrac::solid
