#include "hydrofrac/solid/solid_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hydrofrac/solid/image_materials.hpp"
#include "hydrofrac/solid/thinned_grid.hpp"

namespace hydrofrac::solid {

using protocol::Bounds;
using protocol::SceneError;
using protocol::SceneTable;

namespace {

Vec2 point(const SceneTable& t, const char* key) {
  const auto v = t.numbers(key, 2);
  return {v[0], v[1]};
}

int index_of(const std::vector<std::string>& names, const std::string& name, const SceneTable& t, const char* key,
             const char* what) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "\"" : ", \"") + n + "\"";
    throw SceneError("scene '" + t.source() + "': key '" + t.full_key(key) + "' = \"" + name + "\" names no " + what +
                     " (known: " + known + ")");
  }
  return static_cast<int>(it - names.begin());
}

Mesh read_mesh(const SceneTable& solid, std::vector<Segment> lines, const std::vector<std::string>& materials) {
  const SceneTable m = solid.section("mesh");
  if (m.has("file")) return read_gmsh(m.string("file"));
  const Vec2 lower_left = m.has("lower_left") ? point(m, "lower_left") : Vec2(0, 0);
  const double width = m.number("width_m", Bounds::positive()), height = m.number("height_m", Bounds::positive());
  const std::string generator = m.string_or("generator", "structured");
  if (generator == "structured") {
    const auto cells = m.numbers("cells", 2);
    if (cells[0] < 1 || cells[1] < 1 || cells[0] != std::floor(cells[0]) || cells[1] != std::floor(cells[1]))
      throw SceneError("scene '" + m.source() + "': key '" + m.full_key("cells") + "' must be two integers >= 1");
    if (!m.has("fine_box"))
      return structured_rectangle(lower_left.x(), lower_left.y(), width, height, static_cast<int>(cells[0]),
                                  static_cast<int>(cells[1]));
    // Graded: spacing fine_size_m in the box, growing by `growth` outside it.
    const auto box = m.numbers("fine_box", 4);
    const double h = m.number("fine_size_m", Bounds::positive()), growth = m.number_or("growth", 1.15, {1.0, 2.0});
    return structured_grid(graded_coordinates(lower_left.x(), lower_left.x() + width, box[0], box[2], h, growth),
                           graded_coordinates(lower_left.y(), lower_left.y() + height, box[1], box[3], h, growth));
  }
  if (generator == "thinned") {
    // The structured generator's graded grid with its columns thinned away from the fine rows
    // (thinned_grid.hpp): the same fine box, a fraction of the far-field nodes.
    const auto box = m.numbers("fine_box", 4);
    const double h = m.number("fine_size_m", Bounds::positive()), growth = m.number_or("growth", 1.15, {1.0, 2.0});
    const auto xs = graded_coordinates(lower_left.x(), lower_left.x() + width, box[0], box[2], h, growth);
    const auto ys = graded_coordinates(lower_left.y(), lower_left.y() + height, box[1], box[3], h, growth);
    const double thinning = m.number_or("thinning", 0.5, Bounds::positive());  // widest merged cell / its row's height
    return thinned_grid(xs, ys, nearest_line(ys, box[1]), nearest_line(ys, box[3]), nearest_line(xs, 0.5 * (box[0] + box[2])),
                        thinning);
  }
  if (generator != "gmsh")
    throw SceneError("scene '" + m.source() + "': key '" + m.full_key("generator") + "' = \"" + generator +
                     "\" must be \"structured\", \"thinned\" or \"gmsh\" (or give mesh.file)");
  GeometrySpec g;
  g.lower_left = lower_left;
  g.width_m = width;
  g.height_m = height;
  g.element_size_m = m.number("element_size_m", Bounds::positive());
  g.lines = std::move(lines);
  for (const SceneTable& r : m.tables("refinement"))
    g.refinements.push_back({point(r, "lower_left"), point(r, "upper_right"), r.number("element_size_m", Bounds::positive())});
  for (const SceneTable& i : m.tables("inclusion"))
    g.inclusions.push_back({point(i, "centre"), i.number("radius_m", Bounds::positive()),
                            index_of(materials, i.string("material"), i, "material", "[[solid.material]]")});
  return generate_mesh(g);
}

Support::Edge edge_of(const SceneTable& t) {
  const std::string e = t.string("edge");
  if (e == "left") return Support::Edge::Left;
  if (e == "right") return Support::Edge::Right;
  if (e == "bottom") return Support::Edge::Bottom;
  if (e == "top") return Support::Edge::Top;
  if (e == "outer") return Support::Edge::Outer;
  throw SceneError("scene '" + t.source() + "': key '" + t.full_key("edge") + "' = \"" + e +
                   "\" must be one of \"left\", \"right\", \"bottom\", \"top\", \"outer\"");
}

}  // namespace

SolidScene read_solid_scene(const SceneTable& s) {
  SolidScene scene;
  const std::string plane = s.string_or("plane", "strain");
  if (plane != "strain" && plane != "stress")
    throw SceneError("scene '" + s.source() + "': key '" + s.full_key("plane") + "' = \"" + plane +
                     "\" must be \"strain\" or \"stress\"");
  scene.settings.plane = plane == "strain" ? PlaneModel::Strain : PlaneModel::Stress;
  scene.settings.contact_stiffness_pa_per_m = s.number_or("contact_stiffness_pa_per_m", 0.0, Bounds::at_least(0));
  if (s.has("initial_stress_pa")) {
    const std::vector<double> s0 = s.numbers("initial_stress_pa", 3);
    for (double c : s0)
      if (!std::isfinite(c))
        throw SceneError("scene '" + s.source() + "': key '" + s.full_key("initial_stress_pa") +
                         "' must hold three finite numbers [sxx, syy, sxy] in Pa (tension positive)");
    scene.settings.initial_stress_pa = Eigen::Vector3d(s0[0], s0[1], s0[2]);
  }

  for (const SceneTable& m : s.tables("material")) {
    scene.material_names.push_back(m.string("name"));
    ElasticMaterial mat{m.number("youngs_modulus_pa", Bounds::positive()), m.number("poisson_ratio", {-0.999, 0.499}),
                        m.number("density_kg_per_m3", Bounds::positive())};
    scene.materials.push_back(mat);
  }
  if (scene.materials.empty())
    throw SceneError("scene '" + s.source() + "': no [[" + s.full_key("material") + "]] given; at least one is needed");
  for (const SceneTable& f : s.tables("fracture")) {
    scene.fracture_names.push_back(f.string("name"));
    FractureProperties p;
    p.sigma_max_pa = f.number("sigma_max_pa", Bounds::positive());
    p.tau_max_pa = f.number_or("tau_max_pa", p.sigma_max_pa, Bounds::positive());
    p.phi_n_j_per_m2 = f.number("phi_n_j_per_m2", Bounds::positive());
    p.phi_t_j_per_m2 = f.number_or("phi_t_j_per_m2", p.phi_n_j_per_m2, Bounds::positive());
    p.alpha = f.number_or("alpha", 2.0, Bounds::at_least(2.0));
    p.beta = f.number_or("beta", 2.0, Bounds::at_least(2.0));
    scene.fracture.push_back(p);
  }
  if (scene.fracture.empty())
    throw SceneError("scene '" + s.source() + "': no [[" + s.full_key("fracture") + "]] given; at least one is needed");

  // Facet properties: matrix, per-material interior, contacts, discontinuity lines.
  FacetPropertyRules& rules = scene.facet_rules;
  rules.inside.assign(scene.materials.size(), -1);
  rules.matrix = 0;
  if (auto facets = s.optional_section("facets")) {
    rules.matrix = index_of(scene.fracture_names, facets->string_or("matrix", scene.fracture_names[0]), *facets,
                            "matrix", "[[solid.fracture]]");
    if (facets->has("default_contact"))
      rules.default_contact = index_of(scene.fracture_names, facets->string("default_contact"), *facets,
                                       "default_contact", "[[solid.fracture]]");
    if (auto inside = facets->optional_section("inside"))
      for (const std::string& mat : inside->keys())
        rules.inside[index_of(scene.material_names, mat, *inside, mat.c_str(), "[[solid.material]]")] =
            index_of(scene.fracture_names, inside->string(mat), *inside, mat.c_str(), "[[solid.fracture]]");
  }
  for (const SceneTable& c : s.tables("contact")) {
    const std::vector<std::string> keys = {"first", "second"};
    const int a = index_of(scene.material_names, c.string("first"), c, "first", "[[solid.material]]");
    const int b = index_of(scene.material_names, c.string("second"), c, "second", "[[solid.material]]");
    rules.contacts[std::minmax(a, b)] = index_of(scene.fracture_names, c.string("fracture"), c, "fracture", "[[solid.fracture]]");
  }
  std::vector<Segment> lines;
  for (const SceneTable& d : s.tables("discontinuity")) {
    const Segment seg{point(d, "from"), point(d, "to")};
    rules.lines.push_back({seg.a, seg.b, index_of(scene.fracture_names, d.string("fracture"), d, "fracture", "[[solid.fracture]]")});
    lines.push_back(seg);
  }
  for (const SceneTable& n : s.tables("notch")) {
    scene.notches.push_back({point(n, "from"), point(n, "to")});
    lines.push_back(scene.notches.back());
  }
  for (const SceneTable& c : s.tables("cohesive_path")) {
    scene.cohesive_paths.push_back({point(c, "from"), point(c, "to")});
    lines.push_back(scene.cohesive_paths.back());
  }
  scene.injection_point = s.has("injection_point") ? point(s, "injection_point")
                          : scene.notches.empty()  ? Vec2(0, 0)
                                                   : 0.5 * (scene.notches[0].a + scene.notches[0].b);

  scene.mesh = read_mesh(s, lines, scene.material_names);
  if (auto image = s.optional_section("image")) {
    const MaterialImage img = MaterialImage::load(image->string("path"));
    ImagePlacement place{image->has("lower_left") ? point(*image, "lower_left") : Vec2(0, 0),
                         image->number("pixel_size_m", Bounds::positive())};
    std::map<std::array<std::uint8_t, 3>, int> colours;
    const SceneTable table = image->section("colours");
    for (const std::string& hex : table.keys()) {
      unsigned rgb = 0;
      if (hex.size() != 7 || hex[0] != '#' || std::sscanf(hex.c_str() + 1, "%6x", &rgb) != 1)
        throw SceneError("scene '" + s.source() + "': key '" + table.full_key(hex) + "' must be a colour like \"#a0b1c2\"");
      colours[{static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8), static_cast<std::uint8_t>(rgb)}] =
          index_of(scene.material_names, table.string(hex), table, hex.c_str(), "[[solid.material]]");
    }
    map_image_materials(scene.mesh, img, place, colours);
  }

  for (const SceneTable& sup : s.tables("support")) {
    const std::string fix = sup.string_or("fix", "xy");
    if (fix != "x" && fix != "y" && fix != "xy")
      throw SceneError("scene '" + s.source() + "': key '" + sup.full_key("fix") + "' = \"" + fix + "\" must be \"x\", \"y\" or \"xy\"");
    scene.supports.push_back({edge_of(sup), fix.find('x') != std::string::npos, fix.find('y') != std::string::npos});
  }
  if (scene.supports.empty()) scene.supports.push_back({});

  if (auto r = s.optional_section("relaxation")) {
    const std::string damping = r->string_or("damping", "adaptive");
    if (damping != "adaptive" && damping != "fixed")
      throw SceneError("scene '" + s.source() + "': key '" + r->full_key("damping") + "' = \"" + damping +
                       "\" must be \"adaptive\" or \"fixed\"");
    scene.relaxation.damping = damping == "adaptive" ? Damping::Adaptive : Damping::Fixed;
    scene.relaxation.damping_per_s = r->number_or("damping_per_s", 0.0, Bounds::at_least(0));
    scene.mass_scaling = r->boolean_or("mass_scaling", false);
  }
  const std::string solver = s.string_or("solver", "dynamic-relaxation");
  if (solver != "dynamic-relaxation" && solver != "newton")
    throw SceneError("scene '" + s.source() + "': key '" + s.full_key("solver") + "' = \"" + solver +
                     "\" must be \"dynamic-relaxation\" or \"newton\"");
  scene.newton = solver == "newton";
  if (scene.newton && scene.mass_scaling)
    throw SceneError("scene '" + s.source() + "': key 'solid.relaxation.mass_scaling' = true is for the dynamic "
                     "relaxation; solid.solver = \"newton\" has no masses to scale");
  if (auto nw = s.optional_section("newton")) {
    if (!scene.newton)
      throw SceneError("scene '" + s.source() + "': [solid.newton] needs solid.solver = \"newton\"");
    scene.newton_settings.max_iterations =
        static_cast<std::uint32_t>(nw->integer_or("max_iterations", scene.newton_settings.max_iterations, {1, 1e6}));
    scene.newton_tolerance = nw->number_or("tolerance", scene.newton_tolerance, Bounds::positive());
    scene.newton_settings.trace = nw->boolean_or("trace", false);
    const std::string linear = nw->string_or("linear_solve", "direct");
    if (linear != "direct" && linear != "krylov")
      throw SceneError("scene '" + s.source() + "': key '" + nw->full_key("linear_solve") + "' = \"" + linear +
                       "\" must be \"direct\" (every tangent factorised) or \"krylov\" (GMRES on a kept "
                       "factorisation)");
    scene.newton_settings.linear_solve = linear == "krylov" ? NewtonSettings::LinearSolve::krylov
                                                            : NewtonSettings::LinearSolve::direct;
  }
  if (auto ins = s.optional_section("insertion")) {
    scene.insertion_enabled = ins->boolean_or("enabled", true);
    scene.insertion.simultaneous = ins->number_or("simultaneous", scene.insertion.simultaneous, {0.0, 0.5});
    scene.insertion.max_passes = static_cast<int>(ins->integer_or("max_passes", scene.insertion.max_passes, {1, 1e6}));
    scene.connected_insertion_only = ins->boolean_or("connected_only", false);
    scene.front_insertion_only = ins->boolean_or("front_only", false);
    if (scene.front_insertion_only && !scene.connected_insertion_only)
      throw SceneError("scene '" + s.source() + "': key '" + ins->full_key("front_only") +
                       "' = true needs '" + ins->full_key("connected_only") + "' = true (the front is the connected crack's)");
    scene.max_tip_kink_deg = ins->number_or("max_tip_kink_deg", 180.0, {1.0, 180.0});
    if (scene.max_tip_kink_deg < 180.0 && !scene.front_insertion_only)
      throw SceneError("scene '" + s.source() + "': key '" + ins->full_key("max_tip_kink_deg") +
                       "' limits the turn at the crack's tips: it needs '" + ins->full_key("front_only") + "' = true");
    const std::string traction = ins->string_or("traction", "facet");
    if (traction != "facet" && traction != "nodal" && traction != "tip-force")
      throw SceneError("scene '" + s.source() + "': key '" + ins->full_key("traction") + "' = \"" + traction +
                       "\" must be \"facet\" (mean of the facet's two triangles), \"nodal\" (fan-averaged at its "
                       "ends) or \"tip-force\" (at a tip, from the nodal forces across the facet)");
    scene.insertion.traction = traction == "nodal"       ? TractionEstimate::NodalAverage
                               : traction == "tip-force" ? TractionEstimate::TipForce
                                                         : TractionEstimate::FacetAverage;
  }
  if (auto load = s.optional_section("loading")) {
    scene.initial_pressure_pa = load->number_or("initial_pressure_pa", 0.0, Bounds::at_least(0));
    scene.pressure_rate_pa_per_s = load->number_or("pressure_rate_pa_per_s", 0.0, Bounds::at_least(0));
    scene.start_in_equilibrium = load->boolean_or("start_in_equilibrium", false);
    scene.volume_rate_m2_per_s = load->number_or("volume_rate_m2_per_s", 0.0, Bounds::at_least(0));
    if (scene.volume_rate_m2_per_s > 0 && !scene.newton)
      throw SceneError("scene '" + s.source() + "': key '" + load->full_key("volume_rate_m2_per_s") + "' = " +
                       std::to_string(scene.volume_rate_m2_per_s) +
                       " (volume control) needs solid.solver = \"newton\": the pressure is an unknown of its solve");
    if (scene.volume_rate_m2_per_s > 0 && scene.pressure_rate_pa_per_s > 0)
      throw SceneError("scene '" + s.source() + "': keys '" + load->full_key("volume_rate_m2_per_s") + "' and '" +
                       load->full_key("pressure_rate_pa_per_s") + "' both set: the crack is either volume- or "
                       "pressure-controlled");
  }
  return scene;
}

namespace {

double distance_to_segment(const Vec2& p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + t * ab)).norm();
}

// The interior, uncracked facets whose ends lie on `line` (within tol); none is an error that
// names the line as `what`.
std::vector<int> facets_on_line(const SolidModel& m, const Segment& line, double tol, const std::string& what) {
  std::vector<int> out;
  for (int f = 0; f < m.topology().facet_count(); ++f) {
    const Facet& facet = m.topology().facets()[f];
    if (facet.boundary() || facet.cracked()) continue;
    if (distance_to_segment(m.mesh().nodes[facet.origin_nodes[0]], line) <= tol &&
        distance_to_segment(m.mesh().nodes[facet.origin_nodes[1]], line) <= tol)
      out.push_back(f);
  }
  if (out.empty()) {
    std::ostringstream os;
    os << "the " << what << " from (" << line.a.x() << ", " << line.a.y() << ") to (" << line.b.x() << ", "
       << line.b.y() << ") lies on no mesh edge: put it on a grid line (structured mesh) or use the gmsh generator";
    throw SceneError(os.str());
  }
  return out;
}

}  // namespace

BuiltModel build_model(const SolidScene& scene) {
  BuiltModel out;
  std::vector<int> sets = assign_facet_properties(scene.mesh, scene.facet_rules);
  out.model = std::make_unique<SolidModel>(scene.mesh, scene.materials, scene.fracture, sets, scene.settings);
  SolidModel& m = *out.model;
  const Mesh& mesh = m.mesh();
  Vec2 lo = mesh.nodes.front(), hi = lo;
  for (const Vec2& p : mesh.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double tol = 1e-6 * (hi - lo).norm();

  // Notches: every interior facet lying on a notch line becomes an open crack. Cohesive paths:
  // every interior facet on the line, not already a notch, gets a cohesive interface element.
  for (const Segment& notch : scene.notches)
    for (int f : facets_on_line(m, notch, tol, "notch")) out.notch_interfaces.push_back(m.insert_open_crack(f));
  for (const Segment& path : scene.cohesive_paths)
    for (int f : facets_on_line(m, path, tol, "cohesive path")) out.path_interfaces.push_back(m.insert_interface(f));
  // Supports on the bounding box's edges.
  for (int n = 0; n < mesh.node_count(); ++n) {
    const Vec2& p = mesh.nodes[n];
    const bool left = p.x() < lo.x() + tol, right = p.x() > hi.x() - tol, bottom = p.y() < lo.y() + tol,
               top = p.y() > hi.y() - tol;
    for (const Support& s : scene.supports) {
      const bool on = (s.edge == Support::Edge::Left && left) || (s.edge == Support::Edge::Right && right) ||
                      (s.edge == Support::Edge::Bottom && bottom) || (s.edge == Support::Edge::Top && top) ||
                      (s.edge == Support::Edge::Outer && (left || right || bottom || top));
      if (!on) continue;
      if (s.x) m.fix(n, 0);
      if (s.y) m.fix(n, 1);
    }
  }
  return out;
}

}  // namespace hydrofrac::solid
