#include "cfd/drivers/cfd_case.hpp"
#include "freerun/input_files.hpp"
#include <cmath>
#include <filesystem>

#include "freerun/vehicle.hpp"

#include "cfd/mesh/cyclic_pairing.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "cfd/mesh/plot3d_io.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {

namespace fs = std::filesystem;

namespace {
LinearSolverSettings read_solver(JsonObjectReader r) {
  LinearSolverSettings s;
  s.type = r.choice("type", linear_solver_types());
  s.tolerance = r.number("tolerance");
  s.rel_tol = r.number("rel_tol");
  s.max_iter = r.integer("max_iter");
  r.finish();
  return s;
}
ConvectionScheme read_conv(JsonObjectReader& r, const char* key) {
  const std::string v = r.choice(key, {"upwind", "linear", "linear_upwind", "van_leer", "minmod"});
  bool ok = true;
  return convection_scheme_from_string(v, &ok);
}
GradientSettings read_grad(JsonObjectReader& r, const char* key, const char* lim) {
  GradientSettings g;
  bool ok = true;
  g.scheme = grad_scheme_from_string(r.choice(key, {"gauss_linear", "least_squares"}), &ok);
  g.limited = r.boolean(lim);
  return g;
}
}  // namespace

CfdCase read_cfd_case(const std::string& file) {
  CfdCase c;
  c.file = file;
  const nlohmann::json j = load_json_file(file);
  c.resolved = j;
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  const std::string tag = r.string("freerun");
  r.require(tag == "cfd_case", "freerun", "the file type \"cfd_case\"", "\"" + tag + "\"");
  auto resolve = [&](const std::string& p) { return resolve_relative(file, p); };
  {
    auto m = r.object("mesh");
    c.mesh_kind = m.choice("kind", {"generate", "polymesh", "gmsh", "plot3d"});
    const std::string mesh_rel = m.string("path");
    c.mesh_path = resolve(mesh_rel);
    if (c.mesh_kind == "gmsh" || c.mesh_kind == "generate" || c.mesh_kind == "plot3d")
      check_file_reference(m, "path", c.mesh_path, mesh_rel,
                           c.mesh_kind == "gmsh" ? "a readable gmsh .msh file" : c.mesh_kind == "plot3d" ? "a readable PLOT3D grid" : "a readable mesh specification");
    else if (c.mesh_kind == "polymesh" && !std::filesystem::is_directory(c.mesh_path))
      m.error("path", "a polyMesh directory", "\"" + mesh_rel + "\" (" + c.mesh_path + "): " +
                                                  file_problem(c.mesh_path).value_or("not a directory"));
    if (c.mesh_kind == "generate") c.mesh_level = m.choice("level", {"coarse", "medium", "fine"});
    // optional quality limits (mesh_quality.hpp QualityLimits; checkMesh's when absent)
    // their domains are the key table's, checked by the reader
    auto limit = [&](const char* key, double& v) {
      if (const auto x = m.optional_number(key)) v = *x;
    };
    limit("max_non_orthogonality_deg", c.quality_limits.max_non_orthogonality_deg);
    limit("max_skewness", c.quality_limits.max_skewness);
    limit("max_boundary_skewness", c.quality_limits.max_boundary_skewness);
    // a PLOT3D grid (cfd/mesh/plot3d_io.hpp): its patches from a named layout
    if (c.mesh_kind == "plot3d") c.mesh_layout = m.choice("layout", {"tmr_flat_plate"});
    m.finish();
  }
  {
    auto f = r.object("fluid");
    c.rho = f.quantity("density", Dimension::density);
    c.nu = f.number("kinematic_viscosity_m2ps");
    f.require(c.nu > 0, "kinematic_viscosity_m2ps", "a positive viscosity", format_number(c.nu));
    f.finish();
  }
  {
    auto f = r.object("flow");
    c.speed = f.quantity("speed", Dimension::velocity);
    const auto dir = f.number_array("direction");
    if (dir.size() == 3) c.flow_direction = Vec3(dir[0], dir[1], dir[2]).normalized();
    else f.error("direction", "3 components", std::to_string(dir.size()));
    c.initial_field = f.choice("initial_field", {"uniform", "potential"});
    f.finish();
  }
  {
    auto t = r.object("turbulence");
    // optional; k-omega SST (the model of every case before the Reynolds-stress model) when absent
    c.turbulence = t.has("model") ? t.choice("model", {"laminar", "kOmegaSST", "SSGLRR-omega"}) : "kOmegaSST";
    if (c.turbulence != "laminar") {
      c.turbulence_intensity = t.number("intensity");
      c.viscosity_ratio = t.number("viscosity_ratio");
      if (c.turbulence == "SSGLRR-omega") {
        // the Reynolds-stress model has Menter's wall values only (ssg_lrr_model.hpp)
        c.wall_treatment = "standard";
        if (t.has("wall_treatment"))
          t.choice("wall_treatment", {"standard"});
      } else if (t.has("wall_treatment")) {
        c.wall_treatment = t.choice("wall_treatment", {"cell_blended", "standard", "sublayer_corrected", "automatic"});
      }
      // optional; automatic when absent (y+-robust from the sublayer to the log layer on the TMR
      // plate, docs/validation/flat-plate.md). The resolved configuration carries the treatment
      // the run used; a result whose resolved case has no wall_treatment ran cell_blended.
      c.resolved["turbulence"]["wall_treatment"] = c.wall_treatment;
    }
    t.finish();
  }
  {
    auto b = r.object("boundaries");
    for (const auto& key : b.keys()) {
      auto p = b.object(key);
      const std::string ty =
          p.choice("type", {"velocity_inlet", "pressure_outlet", "far_field", "freestream", "no_slip_wall", "slip", "symmetry",
                            "wedge", "cyclic"});
      const PhysicalBc bc = ty == "velocity_inlet"    ? PhysicalBc::velocity_inlet
                            : ty == "pressure_outlet" ? PhysicalBc::pressure_outlet
                            : ty == "far_field"       ? PhysicalBc::far_field
                            : ty == "freestream"      ? PhysicalBc::freestream
                            : ty == "no_slip_wall"    ? PhysicalBc::no_slip_wall
                            : ty == "slip"            ? PhysicalBc::slip
                            : ty == "symmetry"        ? PhysicalBc::symmetry
                            : ty == "cyclic"          ? PhysicalBc::cyclic
                                                      : PhysicalBc::wedge;
      c.boundaries.push_back({key, bc});
      p.finish();
    }
    b.finish();
  }
  {
    auto s = r.object("schemes");
    c.flow.grad_U = read_grad(s, "grad_U", "grad_U_limited");
    c.flow.grad_p = read_grad(s, "grad_p", "grad_p_limited");
    c.flow.div_U = read_conv(s, "div_U");
    c.flow.bounded_convection = s.boolean("div_U_bounded");
    if (c.turbulence != "laminar") {
      c.div_turbulence = read_conv(s, "div_turbulence");
      c.grad_turbulence = read_grad(s, "grad_turbulence", "grad_turbulence_limited");
    }
    // optional, "all" when absent (the scope of every case made before the key existed, so
    // their resolved configurations and results stay as they were): where the limited
    // gradients of U and of the turbulence fields are used
    const bool any_limited = c.flow.grad_U.limited || c.grad_turbulence.limited;
    if (s.has("gradient_limiter_scope")) {
      const std::string scope = s.choice("gradient_limiter_scope", {"all", "convection"});
      const bool conv = scope == "convection";
      c.flow.grad_U.limit_convection_only = conv;
      c.grad_turbulence.limit_convection_only = conv;
      if (conv && !any_limited)
        s.error("gradient_limiter_scope", "no scope without a limited gradient (grad_U_limited or grad_turbulence_limited true)",
                "\"convection\"");
    }
    c.flow.nonorthogonal_correction = s.boolean("nonorthogonal_correction");
    c.flow.nonorthogonal_correctors = s.integer("nonorthogonal_correctors");
    // optional, false when absent (fv_operators.hpp FaceCorrections): the skewness
    // correction and the boundary faces' non-orthogonal correction, which unstructured
    // meshes (tetrahedra, prisms, split hexahedra) need for second order
    if (const auto v = s.optional_boolean("skew_correction")) c.flow.corrections.skew = *v;
    if (const auto v = s.optional_boolean("boundary_nonorthogonal_correction")) {
      c.flow.corrections.boundary_nonorthogonal = *v;
      if (*v && !c.flow.nonorthogonal_correction)
        s.error("boundary_nonorthogonal_correction", "false unless nonorthogonal_correction is true", "true");
    }
    const std::string ddt = s.choice("ddt", {"steady", "euler", "bdf2"});
    bool ok = true;
    c.flow.ddt = ddt_scheme_from_string(ddt, &ok);
    c.transient = c.flow.ddt != DdtScheme::steady;
    s.finish();
  }
  {
    auto s = r.object("solvers");
    c.flow.U_solver = read_solver(s.object("U"));
    c.flow.p_solver = read_solver(s.object("p"));
    if (c.turbulence != "laminar") c.turbulence_solver = read_solver(s.object("turbulence"));
    s.finish();
  }
  {
    auto s = r.object(c.transient ? "pimple" : "simple");
    c.flow.alpha_U = s.number("relaxation_U");
    c.flow.alpha_p = s.number("relaxation_p");
    if (c.turbulence != "laminar") c.alpha_turbulence = s.number("relaxation_turbulence");
    c.residual_tolerance = s.number("residual_tolerance");
    c.force_tolerance = s.number("force_tolerance");
    c.force_window = s.integer("force_window");
    if (c.transient) {
      c.flow.dt = s.quantity("time_step", Dimension::time);
      c.iterations = s.integer("time_steps");
      c.flow.outer_correctors = s.integer("outer_correctors");
      c.flow.pressure_correctors = s.integer("pressure_correctors");
    } else {
      c.iterations = s.integer("iterations");
    }
    s.finish();
  }
  {
    auto f = r.object("forces");
    if (const auto* p = f.raw("patches"); p && p->is_array())
      for (const auto& x : *p) c.force_patches.push_back(x.get<std::string>());
    else
      f.error("patches", "an array of patch names", "none");
    c.reference_point = f.quantity3("reference_point", Dimension::length);
    c.reference_area = f.quantity("reference_area", Dimension::area);
    c.reference_length = f.quantity("reference_length", Dimension::length);
    c.mesh_axes = f.choice("mesh_axes", {"body", "x_aft"});
    f.finish();
  }
  if (r.has("trip_wire")) {
    auto t = r.object("trip_wire");
    CfdCase::TripWireInput w;
    w.patch = t.string("patch");
    w.position = t.quantity3("position", Dimension::length);
    w.diameter = t.quantity("diameter", Dimension::length);
    w.drag_coefficient = t.number("drag_coefficient");
    if (t.has("source")) t.string("source");
    t.finish();
    c.trip_wire = w;
  }
  // a unit axis from a 3-component array, or an error naming the key
  auto read_axis = [](JsonObjectReader& o, const char* key) {
    const auto a = o.number_array(key);
    if (a.size() != 3) {
      o.error(key, "3 components", std::to_string(a.size()));
      return Vec3(Vec3::UnitX());
    }
    const Vec3 v(a[0], a[1], a[2]);
    if (!(v.norm() > 0) || !v.allFinite()) {
      o.error(key, "a non-zero direction", "[" + format_number(a[0]) + ", " + format_number(a[1]) + ", " + format_number(a[2]) + "]");
      return Vec3(Vec3::UnitX());
    }
    return Vec3(v.normalized());
  };
  if (r.has("cyclic")) {
    auto y = r.object("cyclic");
    CfdCase::CyclicInput ci;
    ci.patch_a = y.string("patch_a");
    ci.patch_b = y.string("patch_b");
    y.require(ci.patch_a != ci.patch_b, "patch_b", "a patch other than patch_a", "\"" + ci.patch_b + "\"");
    ci.axis = read_axis(y, "axis");
    ci.axis_point = y.quantity3("axis_point", Dimension::length);
    ci.sectors = y.integer("sectors");
    y.require(ci.sectors >= 2, "sectors", "an integer >= 2 (the angle is 2 pi / sectors)", std::to_string(ci.sectors));
    y.finish();
    if (c.mesh_kind != "gmsh" && c.mesh_kind != "polymesh")
      d.add(file, "/cyclic", "a gmsh or polyMesh mesh (the generated meshes have no cyclic sides)", "mesh kind \"" + c.mesh_kind + "\"");
    // the pair's patches are the cyclic boundaries, and only they
    for (const auto& [name, bc] : c.boundaries) {
      const bool in_pair = name == ci.patch_a || name == ci.patch_b;
      if (in_pair && bc != PhysicalBc::cyclic)
        d.add(file, "/boundaries/" + name + "/type", "\"cyclic\" (the patch is in /cyclic)", "another type");
      if (!in_pair && bc == PhysicalBc::cyclic)
        d.add(file, "/boundaries/" + name + "/type", "\"cyclic\" only on /cyclic/patch_a or patch_b",
              "\"cyclic\" on '" + name + "'");
    }
    for (const auto* n : {&ci.patch_a, &ci.patch_b}) {
      bool found = false;
      for (const auto& [name, bc] : c.boundaries) found = found || name == *n;
      if (!found) d.add(file, "/boundaries/" + *n, "a \"cyclic\" boundary for the patch of /cyclic", "none");
    }
    c.cyclic = ci;
  } else {
    for (const auto& [name, bc] : c.boundaries)
      if (bc == PhysicalBc::cyclic)
        d.add(file, "/boundaries/" + name + "/type", "\"cyclic\" only with a /cyclic block naming the pair", "no /cyclic");
  }
  if (r.has("rotating_frame")) {
    auto y = r.object("rotating_frame");
    CfdCase::RotatingFrameInput fi;
    fi.axis = read_axis(y, "axis");
    fi.axis_point = y.quantity3("axis_point", Dimension::length);
    fi.rpm = y.number("rpm");
    y.require(fi.rpm > 0 && std::isfinite(fi.rpm), "rpm", "a positive rate (the axis gives the sense)", format_number(fi.rpm));
    y.finish();
    // the potential start is of the absolute flow without the frame's rotation
    if (c.initial_field != "uniform")
      d.add(file, "/flow/initial_field", "\"uniform\" with a rotating frame", "\"" + c.initial_field + "\"");
    if (c.transient) d.add(file, "/schemes/ddt", "\"steady\" with a rotating frame (a steady rotation)", "a transient scheme");
    c.rotating_frame = fi;
  }
  {
    auto o = r.object("output");
    c.output_dir = resolve(o.string("directory"));
    c.checkpoint_interval = o.integer("checkpoint_interval");
    c.progress_interval = o.integer("progress_interval");
    c.write_vtk = o.boolean("vtk");
    o.finish();
  }
  r.finish();
  d.throw_if_any();
  return c;
}

Eigen::Matrix3d mesh_to_body(const CfdCase& c) {
  if (c.mesh_axes == "x_aft") return Eigen::Vector3d(-1, 1, -1).asDiagonal();
  return Eigen::Matrix3d::Identity();
}

void couple_case_cyclic(const CfdCase& c, Mesh& m) {
  if (!c.cyclic) return;
  const auto& y = *c.cyclic;
  for (const auto* n : {&y.patch_a, &y.patch_b})
    if (m.find_patch(*n) < 0) throw InputError(c.file, "/cyclic", "patches of the mesh", "no patch '" + *n + "'");
  couple_cyclic(m, pair_cyclic_patches(m, y.patch_a, y.patch_b, y.axis_point, y.axis, 2 * 3.14159265358979323846 / y.sectors,
                                       c.file + " (/cyclic, mesh " + c.mesh_path + ")"));
}

Mesh load_case_mesh(const CfdCase& c) {
  if (c.mesh_kind == "polymesh") {
    Mesh m = read_polymesh(c.mesh_path);
    couple_case_cyclic(c, m);
    return m;
  }
  if (c.mesh_kind == "plot3d") return tmr_flat_plate_mesh(read_plot3d(c.mesh_path, 2), c.mesh_path);
  if (c.mesh_kind == "gmsh") {
    // a .msh file has physical names but no patch kinds: the case's conditions give them
    // (no_slip_wall a wall, for the wall distance and the wall treatment; slip and symmetry
    // a symmetry plane; wedge a wedge)
    Mesh m = read_gmsh(c.mesh_path);
    for (auto& p : m.patches)
      for (const auto& [name, bc] : c.boundaries)
        if (name == p.name) {
          if (bc == PhysicalBc::no_slip_wall) p.kind = PatchKind::wall;
          else if (bc == PhysicalBc::slip || bc == PhysicalBc::symmetry) p.kind = PatchKind::symmetry;
          else if (bc == PhysicalBc::wedge) p.kind = PatchKind::wedge;
        }
    couple_case_cyclic(c, m);
    return m;
  }
  const auto spec = read_revolution_mesh_spec(c.mesh_path);
  const auto at = at_level(spec, mesh_level_from_string(c.mesh_level, c.file));
  check_revolution_mesh_memory(at, c.mesh_path, true);
  Mesh m = make_revolution_mesh(at);
  validate_mesh(m, c.mesh_path);
  return m;
}

void check_case_against_mesh(const CfdCase& c, const Mesh& m) {
  require_mesh_quality(m, c.quality_limits, c.file, "/mesh");
  Diagnostics d;
  for (const auto& p : m.patches) {
    bool found = false;
    for (const auto& [name, bc] : c.boundaries) found = found || name == p.name;
    if (!found) d.add(c.file, "/boundaries/" + p.name, "a boundary condition for mesh patch '" + p.name + "'", "none");
  }
  for (const auto& [name, bc] : c.boundaries) {
    const int pi = m.find_patch(name);
    if (pi < 0) {
      d.add(c.file, "/boundaries/" + name, "a patch of the mesh", "no patch '" + name + "'");
      continue;
    }
    if (bc == PhysicalBc::wedge && m.patches[pi].kind != PatchKind::wedge)
      d.add(c.file, "/boundaries/" + name + "/type", "wedge only on wedge patches", "patch kind " + to_string(m.patches[pi].kind));
    // the wall distance and the wall treatment take the mesh's wall patches: a wall
    // condition on another kind would leave the turbulence model without its wall
    if (bc == PhysicalBc::no_slip_wall && m.patches[pi].kind != PatchKind::wall)
      d.add(c.file, "/boundaries/" + name + "/type", "no_slip_wall only on a wall patch (polyMesh boundary type wall)",
            "patch kind " + to_string(m.patches[pi].kind));
  }
  for (const auto& f : c.force_patches)
    if (m.find_patch(f) < 0) d.add(c.file, "/forces/patches", "patch names of the mesh", "'" + f + "'");
  if (c.trip_wire) {
    const int pi = m.find_patch(c.trip_wire->patch);
    if (pi < 0 || m.patches[pi].kind != PatchKind::wall)
      d.add(c.file, "/trip_wire/patch", "a wall patch of the mesh",
            pi < 0 ? "no patch '" + c.trip_wire->patch + "'" : "patch kind " + to_string(m.patches[pi].kind));
  }
  d.throw_if_any();
}

void require_moving_body_case(const std::string& case_path, const CfdCase& c) {
  if (c.trip_wire)
    throw InputError(case_path, "/trip_wire", "no trip wire (only `freerun cfd run` models one)", "a trip_wire object");
  if (c.turbulence == "SSGLRR-omega")
    throw InputError(case_path, "/turbulence/model", "laminar or kOmegaSST (only `freerun cfd run` has the Reynolds-stress model)",
                     "\"SSGLRR-omega\"");
  if (c.cyclic || c.rotating_frame)
    throw InputError(case_path, c.cyclic ? "/cyclic" : "/rotating_frame",
                     "no cyclic sides or rotating frame (only `freerun cfd run` and `freerun propeller open-water` take them)",
                     c.cyclic ? "a cyclic object" : "a rotating_frame object");
}

}  // namespace freerun::cfd
