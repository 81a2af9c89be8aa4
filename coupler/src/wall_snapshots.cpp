#include "hydrofrac/coupler/wall_snapshots.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

#include "hydrofrac/output/h5_arrays.hpp"
#include "hydrofrac/output/xdmf.hpp"

namespace hydrofrac::coupler {

using output::create_group;
using output::write_array;
using output::write_attribute;

WallSnapshots::WallSnapshots(hid_t file, const std::string& h5_path) : file_(file) {
  set_paths(h5_path);
  H5Gclose(create_group(file_, "fields/walls"));
}

WallSnapshots::WallSnapshots(hid_t file, const std::string& h5_path, const protocol::StateReader& r) : file_(file) {
  set_paths(h5_path);
  const std::vector<double> times = r.doubles("snapshots/time_s");
  const std::vector<std::int64_t> sizes = r.integers("snapshots/sizes");
  if (sizes.size() != 2 * times.size())
    throw std::runtime_error("the state file '" + r.path() + "': the crack snapshots do not add up");
  for (std::size_t i = 0; i < times.size(); ++i)
    written_.push_back({group_name(i), times[i], static_cast<std::size_t>(sizes[2 * i]), static_cast<std::size_t>(sizes[2 * i + 1])});
  // Snapshots after the restart point: written again by the continued run.
  for (std::size_t i = written_.size();; ++i) {
    const std::string g = group_name(i);
    if (H5Lexists(file_, g.c_str(), H5P_DEFAULT) <= 0) break;
    H5Ldelete(file_, g.c_str(), H5P_DEFAULT);
  }
  if (!written_.empty()) write_xdmf();
}

void WallSnapshots::save(protocol::StateWriter& w) const {
  std::vector<double> times;
  std::vector<std::int64_t> sizes;
  for (const Entry& e : written_) {
    times.push_back(e.time_s);
    sizes.insert(sizes.end(), {static_cast<std::int64_t>(e.nodes), static_cast<std::int64_t>(e.segments)});
  }
  w.put("snapshots/time_s", times);
  w.put_integers("snapshots/sizes", sizes);
}

void WallSnapshots::set_paths(const std::string& h5_path) {
  const std::filesystem::path p(h5_path);
  h5_name_ = p.filename().string();
  xdmf_path_ = (p.parent_path() / (p.stem().string() + ".xdmf")).string();
}

std::string WallSnapshots::group_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return std::string("fields/walls/") + name;
}

void WallSnapshots::write(double time_s, std::uint64_t step, const protocol::WallMesh& walls,
                          const protocol::WallLoads* loads) {
  const std::string group_path = group_name(written_.size());
  hid_t g = create_group(file_, group_path);

  std::unordered_map<std::uint32_t, std::uint32_t> local;
  std::vector<double> xy, velocity;
  for (const protocol::WallNode& n : walls.nodes) {
    local.emplace(n.id, static_cast<std::uint32_t>(local.size()));
    xy.insert(xy.end(), {n.x, n.y});
    velocity.insert(velocity.end(), {n.vx, n.vy});
  }
  // The loads were computed on the walls before the solid's last advance; when that advance
  // inserted elements the segment lists differ and the loads are not matched up (zeros).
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
  write_array(g, "xy", xy, 2);
  write_array(g, "velocity", velocity, 2);
  write_array(g, "segments", segments, 2);
  write_array(g, "element", element);
  write_array(g, "side", side);
  write_array(g, "pressure_pa", pressure);
  write_array(g, "wetted", wetted);
  write_attribute(g, "time_s", time_s);
  write_attribute(g, "step", static_cast<double>(step));
  H5Gclose(g);
  written_.push_back({group_path, time_s, walls.nodes.size(), walls.segments.size()});
  write_xdmf();
}

void WallSnapshots::write_xdmf() const {
  std::vector<output::XdmfGrid> grids;
  for (const Entry& e : written_) {
    auto array = [&](const char* name, std::size_t rows, std::size_t columns, bool integer, bool on_cells) {
      return output::XdmfArray{name, e.group + "/" + name, rows, columns, 0, integer, columns == 2, on_cells};
    };
    grids.push_back({e.group, e.time_s, output::xdmf_cells(h5_name_, "Polyline", array("segments", e.segments, 2, true, true)),
                     output::xdmf_xy(h5_name_, array("xy", e.nodes, 2, false, false)),
                     {array("pressure_pa", e.segments, 0, false, true), array("wetted", e.segments, 0, false, true),
                      array("element", e.segments, 0, true, true), array("velocity", e.nodes, 2, false, false)}});
  }
  output::write_xdmf(xdmf_path_, h5_name_, "walls", grids);
}

}  // namespace hydrofrac::coupler
