#include "hydrofrac/solid/gmsh_mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace hydrofrac::solid {

namespace {

// Gmsh keeps global state: one user at a time.
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

class GmshSession {
 public:
  GmshSession() : lock_(gmsh_mutex()) {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
  }
  ~GmshSession() { gmsh::finalize(); }

 private:
  std::lock_guard<std::mutex> lock_;
};

// Extracts nodes and 3-node triangles of every surface; `material_of(surface tag)`.
template <class MaterialOf>
Mesh extract(MaterialOf material_of) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  Mesh mesh;
  std::map<std::size_t, int> index;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    index[node_tags[i]] = static_cast<int>(mesh.nodes.size());
    mesh.nodes.emplace_back(coords[3 * i], coords[3 * i + 1]);
  }
  std::vector<std::pair<int, int>> surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (auto [dim, tag] : surfaces) {
    std::vector<std::size_t> elements, nodes;
    gmsh::model::mesh::getElementsByType(2, elements, nodes, tag);
    const std::size_t first = mesh.triangles.size();
    int negative = 0;
    for (std::size_t e = 0; e < elements.size(); ++e) {
      mesh.triangles.push_back({index.at(nodes[3 * e]), index.at(nodes[3 * e + 1]), index.at(nodes[3 * e + 2])});
      mesh.material.push_back(material_of(tag));
      negative += mesh.signed_area(static_cast<int>(mesh.triangles.size() - 1)) < 0;
    }
    const std::size_t count = elements.size();
    if (negative == static_cast<int>(count)) {
      for (std::size_t t = first; t < mesh.triangles.size(); ++t) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    } else if (negative > 0) {
      for (std::size_t e = 0; e < count; ++e)
        if (mesh.signed_area(static_cast<int>(first + e)) < 0)
          throw std::invalid_argument("Gmsh element " + std::to_string(elements[e]) + " of surface " +
                                      std::to_string(tag) + " is inverted while its neighbours are not");
    }
  }
  // Drop nodes no triangle uses (geometry points, 1D-only nodes).
  std::vector<int> used(mesh.nodes.size(), -1);
  Mesh compact;
  for (Triangle& t : mesh.triangles)
    for (int& n : t) {
      if (used[n] < 0) {
        used[n] = static_cast<int>(compact.nodes.size());
        compact.nodes.push_back(mesh.nodes[n]);
      }
      n = used[n];
    }
  compact.triangles = std::move(mesh.triangles);
  compact.material = std::move(mesh.material);
  compact.validate();
  return compact;
}

}  // namespace

Mesh generate_mesh(const GeometrySpec& spec) {
  if (!(spec.width_m > 0 && spec.height_m > 0 && spec.element_size_m > 0))
    throw std::invalid_argument("mesh geometry needs a positive width, height and element size");
  GmshSession session;
  try {
    namespace occ = gmsh::model::occ;
    gmsh::model::add("hydrofrac");
    const int box = occ::addRectangle(spec.lower_left.x(), spec.lower_left.y(), 0, spec.width_m, spec.height_m);
    std::vector<std::pair<int, int>> tools;
    for (const Inclusion& inc : spec.inclusions)
      tools.emplace_back(2, occ::addDisk(inc.centre.x(), inc.centre.y(), 0, inc.radius_m, inc.radius_m));
    for (const Segment& s : spec.lines) {
      const int p = occ::addPoint(s.a.x(), s.a.y(), 0), q = occ::addPoint(s.b.x(), s.b.y(), 0);
      tools.emplace_back(1, occ::addLine(p, q));
    }
    std::vector<std::pair<int, int>> out;
    std::vector<std::vector<std::pair<int, int>>> map;
    if (!tools.empty()) occ::fragment({{2, box}}, tools, out, map);
    occ::synchronize();

    // Sizes: the coarse size everywhere, boxes finer, with a smooth transition.
    gmsh::option::setNumber("Mesh.MeshSizeMax", spec.element_size_m);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    // Circles with at least 32 edges: the inclusion's area is then within 0.7 % of pi r^2.
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 32);
    std::vector<double> fields;
    for (const RefinementBox& r : spec.refinements) {
      const int f = gmsh::model::mesh::field::add("Box");
      gmsh::model::mesh::field::setNumber(f, "VIn", r.element_size_m);
      gmsh::model::mesh::field::setNumber(f, "VOut", spec.element_size_m);
      gmsh::model::mesh::field::setNumber(f, "XMin", r.lower_left.x());
      gmsh::model::mesh::field::setNumber(f, "YMin", r.lower_left.y());
      gmsh::model::mesh::field::setNumber(f, "XMax", r.upper_right.x());
      gmsh::model::mesh::field::setNumber(f, "YMax", r.upper_right.y());
      gmsh::model::mesh::field::setNumber(f, "Thickness",
                                          spec.size_transition_m > 0 ? spec.size_transition_m : 3 * r.element_size_m);
      fields.push_back(f);
    }
    if (!fields.empty()) {
      const int min = gmsh::model::mesh::field::add("Min");
      gmsh::model::mesh::field::setNumbers(min, "FieldsList", fields);
      gmsh::model::mesh::field::setAsBackgroundMesh(min);
    }
    gmsh::model::mesh::generate(2);

    // A surface is an inclusion when its centre of mass lies in one of the disks.
    return extract([&](int surface) {
      double x = 0, y = 0, z = 0;
      occ::getCenterOfMass(2, surface, x, y, z);
      for (const Inclusion& inc : spec.inclusions)
        if ((Vec2(x, y) - inc.centre).norm() < inc.radius_m) return inc.material;
      return 0;
    });
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("Gmsh could not mesh the scene geometry: ") + e.what());
  }
}

Mesh read_gmsh(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("mesh file '" + path + "' does not exist");
  GmshSession session;
  try {
    gmsh::open(path);
    return extract([](int surface) {
      std::vector<int> physical;
      gmsh::model::getPhysicalGroupsForEntity(2, surface, physical);
      return physical.empty() ? 0 : physical.front() - 1;
    });
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read mesh file '" + path + "': " + e.what());
  }
}

}  // namespace hydrofrac::solid
