#include "hydrofrac/fluid/lattice_fields.hpp"

#include <cstdio>
#include <filesystem>

namespace hydrofrac::fluid {

LatticeFields::LatticeFields(const std::string& h5_path, const Window& window, const LatticeUnits& units)
    : file_(h5_path), window_(window), units_(units) {
  const std::filesystem::path p(h5_path);
  h5_name_ = p.filename().string();
  xdmf_path_ = (p.parent_path() / (p.stem().string() + ".xdmf")).string();
  output::write_attribute(file_.handle(), "x0_m", window.x0_m);
  output::write_attribute(file_.handle(), "y0_m", window.y0_m);
  output::write_attribute(file_.handle(), "dx_m", units.dx_m);
  output::write_attribute(file_.handle(), "nx", window.nx);
  output::write_attribute(file_.handle(), "ny", window.ny);
}

void LatticeFields::write(double time_s, const Lattice& lat) {
  char name[32];
  std::snprintf(name, sizeof name, "fields/%06zu", grids_.size());
  const std::string group(name);
  const hid_t g = output::create_group(file_.handle(), group);
  const std::size_t cells = static_cast<std::size_t>(lat.cells());
  std::vector<float> pressure(cells, 0.0f), velocity(2 * cells, 0.0f), fraction(cells, 1.0f);
  for (int c : lat.active_cells()) {
    double ux, uy;
    lat.velocity(c, ux, uy);
    pressure[c] = static_cast<float>(units_.pressure_to_pa(lat.pressure(c)));
    velocity[2 * c] = static_cast<float>(units_.velocity_to_m_per_s(ux));
    velocity[2 * c + 1] = static_cast<float>(units_.velocity_to_m_per_s(uy));
  }
  for (std::size_t c = 0; c < cells; ++c) fraction[c] = static_cast<float>(lat.solid_fraction[c]);
  const hsize_t ny = static_cast<hsize_t>(window_.ny), nx = static_cast<hsize_t>(window_.nx);
  output::write_compressed_float(g, "pressure_pa", pressure, {ny, nx});
  output::write_compressed_float(g, "velocity_m_per_s", velocity, {ny, nx, 2});
  output::write_compressed_float(g, "solid_fraction", fraction, {ny, nx});
  output::write_attribute(g, "time_s", time_s);
  H5Gclose(g);
  file_.flush();

  auto a = [&](const char* array, std::size_t components) {
    return output::XdmfArray{array, group + "/" + array, ny, nx, components, false, components == 2, true, 4};
  };
  grids_.push_back({group, time_s, output::xdmf_lattice_topology(window_.nx, window_.ny),
                    output::xdmf_lattice_geometry(window_.x0_m, window_.y0_m, units_.dx_m),
                    {a("pressure_pa", 0), a("velocity_m_per_s", 2), a("solid_fraction", 0)}});
  output::write_xdmf(xdmf_path_, h5_name_, "lattice", grids_);
}

}  // namespace hydrofrac::fluid
