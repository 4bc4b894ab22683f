#include "freerun/vehicle.hpp"
#include "freerun/input_files.hpp"

#include <Eigen/Eigenvalues>
#include <filesystem>

namespace freerun {

std::string resolve_relative(const std::string& file, const std::string& relative) {
  namespace fs = std::filesystem;
  fs::path p(relative);
  if (p.is_absolute() || file.empty()) return p.lexically_normal().string();
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

int Vehicle::plane_index(const std::string& n) const {
  for (std::size_t i = 0; i < planes.planes.size(); ++i)
    if (planes.planes[i].name == n) return static_cast<int>(i);
  return -1;
}

std::shared_ptr<const PropellerCurves> parse_propeller_curves(JsonObjectReader& r) {
  const std::string kind = r.choice("kind", {"wageningen-b", "table"});
  std::shared_ptr<const PropellerCurves> out;
  if (kind == "wageningen-b") {
    const int Z = r.integer("blades", 4);
    const double PD = r.number("pitch_ratio", 1.0);
    const double AE = r.number("area_ratio", 0.55);
    const auto Re = r.optional_number("reynolds");
    out = std::make_shared<WageningenBCurves>(Z, PD, AE, Re);
  } else {
    auto J = r.number_array("J");
    auto KT = r.number_array("KT");
    auto KQ = r.number_array("KQ");
    const std::string src = r.string("source", "");
    bool ok = r.require(J.size() >= 2, "J", "at least 2 points", std::to_string(J.size())) &&
              r.require(KT.size() == J.size(), "KT", std::to_string(J.size()) + " values like J",
                        std::to_string(KT.size())) &&
              r.require(KQ.size() == J.size(), "KQ", std::to_string(J.size()) + " values like J",
                        std::to_string(KQ.size()));
    for (std::size_t i = 1; ok && i < J.size(); ++i)
      ok = r.require(J[i] > J[i - 1], "J", "strictly increasing values",
                     format_number(J[i - 1]) + " then " + format_number(J[i]));
    if (ok) out = std::make_shared<TablePropellerCurves>(J, KT, KQ, src);
  }
  r.finish();
  return out;
}

namespace {

void read_planes(JsonObjectReader& r, std::vector<ControlPlane>& planes, double default_x) {
  const auto limit = r.quantity("angle_limit", Dimension::angle, 30 * deg);
  const auto rate = r.quantity("rate_limit", Dimension::angular_rate, 30 * deg);
  const double x = r.optional_quantity("x", Dimension::length).value_or(default_x);
  const double root = r.optional_quantity("root_radius", Dimension::length).value_or(0.0);
  const double span = r.optional_quantity("span", Dimension::length).value_or(0.0);
  const double chord = r.optional_quantity("chord", Dimension::length).value_or(0.0);
  const double z = r.optional_quantity("z", Dimension::length).value_or(0.0);
  for (auto& p : planes) {
    p.angle_limit = limit;
    p.rate_limit = rate;
    p.span = span;
    p.chord = chord;
    const Vec3 axis(0, std::cos(p.dihedral), -std::sin(p.dihedral));
    p.position = Vec3(x, 0, z) + root * axis;
  }
}

Mat3 read_inertia(JsonObjectReader& r) {
  const double Ixx = r.quantity("Ixx", Dimension::inertia), Iyy = r.quantity("Iyy", Dimension::inertia),
               Izz = r.quantity("Izz", Dimension::inertia);
  const double Ixy = r.optional_quantity("Ixy", Dimension::inertia).value_or(0.0),
               Ixz = r.optional_quantity("Ixz", Dimension::inertia).value_or(0.0),
               Iyz = r.optional_quantity("Iyz", Dimension::inertia).value_or(0.0);
  r.finish();
  Mat3 I;
  I << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
  return I;
}

void check_inertia(const JsonObjectReader& r, const Mat3& I, const char* key) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 ev = es.eigenvalues();
  if (ev.minCoeff() <= 0) {
    r.error(key, "a positive definite inertia tensor",
            "principal moments " + format_number(ev(0)) + ", " + format_number(ev(1)) + ", " +
                format_number(ev(2)) + " kg m^2");
    return;
  }
  // a real body satisfies I1 + I2 >= I3 for every permutation of its principal moments
  const double tol = 1e-9 * ev.sum();
  if (ev(0) + ev(1) < ev(2) - tol)
    r.error(key, "principal moments satisfying the triangle inequality I1 + I2 >= I3",
            format_number(ev(0)) + " + " + format_number(ev(1)) + " < " + format_number(ev(2)) +
                " kg m^2");
}

}  // namespace

Vehicle parse_vehicle(const nlohmann::json& j, const std::string& file, Diagnostics& diag) {
  Vehicle v;
  v.file = file;
  JsonObjectReader r(j, file, "", diag);
  if (!r.valid()) return v;
  const std::string tag = r.string("freerun", "");
  r.require(tag == "vehicle", "freerun", "\"vehicle\" (the file type)", "\"" + tag + "\"");
  v.name = r.string("name", "");
  v.reference_length = r.quantity("reference_length", Dimension::length, 1.0);
  v.density = r.quantity("water_density", Dimension::density, 1000.0);
  v.gravity = r.quantity("gravity", Dimension::acceleration, 9.81);
  v.mass.mass = r.quantity("mass", Dimension::mass, 1.0);
  v.nose_x = r.quantity("nose_x", Dimension::length, 0.0);
  v.mass.r_G = r.quantity3("cg", Dimension::length);
  v.r_B = r.quantity3("cb", Dimension::length);

  // buoyancy: a displaced volume, or a buoyancy force
  const auto vol = r.optional_quantity("displaced_volume", Dimension::volume);
  const auto buoy = r.optional_quantity("buoyancy", Dimension::force);
  if (vol && buoy) {
    r.error("buoyancy_N", "either displaced_volume_m3 or buoyancy_N", "both");
  } else if (vol) {
    v.volume = *vol;
  } else if (buoy) {
    v.volume = *buoy / (v.density * v.gravity);
  } else {
    r.error("displaced_volume_<unit>", "key 'displaced_volume_m3' or 'buoyancy_N'", "neither");
  }
  r.require(v.volume > 0, "displaced_volume_m3", "a positive displaced volume",
            format_number(v.volume));

  const std::string about = r.choice("inertia_about", {"cg", "origin"});
  auto ir = r.object("inertia");
  const Mat3 I = read_inertia(ir);
  check_inertia(r, I, "inertia");
  if (about == "cg") {
    v.inertia_cg = I;
    v.mass.I_O = inertia_about_origin(I, v.mass.mass, v.mass.r_G);
  } else {
    v.mass.I_O = I;
    v.inertia_cg = inertia_about_origin(I, -v.mass.mass, v.mass.r_G);  // shift back to G
  }

  // hull reference (the mesher reads the whole object)
  if (auto h = r.optional_object("hull")) {
    // the forms of include/freerun/hull_geometry.hpp and the fast model's reference forms
    v.hull.form = h->choice("form", {"suboff", "spheroid", "spheroid6", "myring", "bb2-parametric",
                                     "bb2-published"});
    v.hull.length = h->quantity("length", Dimension::length, v.reference_length);
    v.hull.diameter = h->quantity("diameter", Dimension::length, 0.0);
    if (const auto g = h->optional_string("geometry"); g && !file_problem(file))
      check_file_reference(*h, "geometry", resolve_relative(file, *g), *g, "a readable body_geometry file");
    if (const auto* raw = r.raw("hull")) v.hull.definition = *raw;
    // other hull keys belong to the hull form; the mesher validates them
  }

  // stern planes (a bare hull has none)
  if (auto so = r.optional_object("stern")) {
    auto& s = *so;
    const std::string cfg = s.choice("configuration", {"x", "cruciform"});
    v.planes.stern = cfg == "x" ? SternConfiguration::x_stern : SternConfiguration::cruciform;
    auto planes = standard_stern_planes(v.planes.stern);
    read_planes(s, planes, 0.0);
    s.finish();
    v.planes.planes = planes;
  }
  if (auto s = r.optional_object("sail_planes")) {
    auto planes = standard_sail_planes();
    read_planes(*s, planes, 0.0);
    s->finish();
    v.planes.planes.insert(v.planes.planes.end(), planes.begin(), planes.end());
  }
  if (!v.planes.planes.empty())  // required with planes, meaningless without
    v.planes.servo_time_constant = r.quantity("servo_time_constant", Dimension::time, 0.05);

  if (auto so = r.optional_object("sail")) {
    auto& s = *so;
    Sail sail;
    sail.leading_edge_root = s.quantity3("leading_edge_root", Dimension::length);
    sail.height = s.quantity("height", Dimension::length, 0.0);
    sail.chord = s.quantity("chord", Dimension::length, 0.0);
    sail.thickness_ratio = s.number("thickness_ratio", 0.0);
    s.finish();
    v.sail = sail;
  }

  if (auto p = r.optional_object("propeller")) {
    Propeller prop;
    prop.diameter = p->quantity("diameter", Dimension::length, 1.0);
    prop.position = p->quantity3("position", Dimension::length);
    prop.wake_fraction = p->number("wake_fraction", 0.0);
    prop.thrust_deduction = p->number("thrust_deduction", 0.0);
    prop.rotation_sign = p->choice("rotation", {"right", "left"}) == "right" ? 1 : -1;
    prop.hub_radius = p->optional_quantity("hub_radius", Dimension::length).value_or(0.0);
    prop.disk_thickness = p->optional_quantity("disk_thickness", Dimension::length).value_or(0.0);
    auto c = p->object("curves");
    if (c.valid()) prop.curves = parse_propeller_curves(c);
    p->finish();
    v.propeller = prop;
  }

  if (auto ao = r.optional_object("autopilot")) {
    auto& a = *ao;
    auto& g = v.autopilot;
    g.Py = a.quantity("Py", Dimension::angle_per_length);
    g.Dy = a.quantity("Dy", Dimension::angle_per_velocity);
    g.Pz = a.quantity("Pz", Dimension::angle_per_length);
    g.Dz = a.quantity("Dz", Dimension::angle_per_velocity);
    g.Ptheta = a.quantity("Ptheta", Dimension::angle_per_angle);
    g.Dtheta = a.quantity("Dtheta", Dimension::angle_per_angular_rate);
    g.Ppsi = a.quantity("Ppsi", Dimension::angle_per_angle);
    g.Dpsi = a.quantity("Dpsi", Dimension::angle_per_angular_rate);
    a.finish();
  }
  if (auto c = r.optional_string("coefficients")) {
    v.coefficients_file = resolve_relative(file, *c);
    // checked where it is named when the vehicle comes from a file (not a JSON built in memory)
    if (!file_problem(file)) check_file_reference(r, "coefficients", v.coefficients_file, *c, "a readable coefficient file");
  }
  r.finish();

  // resolved configuration, SI
  nlohmann::json res;
  res["name"] = v.name;
  res["file"] = file;
  res["reference_length_m"] = v.reference_length;
  res["water_density_kgpm3"] = v.density;
  res["gravity_mps2"] = v.gravity;
  res["mass_kg"] = v.mass.mass;
  res["cg_m"] = {v.mass.r_G.x(), v.mass.r_G.y(), v.mass.r_G.z()};
  res["cb_m"] = {v.r_B.x(), v.r_B.y(), v.r_B.z()};
  res["displaced_volume_m3"] = v.volume;
  res["weight_N"] = v.weight();
  res["buoyancy_N"] = v.buoyancy();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) res["inertia_about_origin_kgm2"][a][b] = v.mass.I_O(a, b);
  res["stern"] = v.planes.stern == SternConfiguration::x_stern ? "x" : "cruciform";
  for (const auto& p : v.planes.planes)
    res["planes"].push_back({{"name", p.name},
                             {"mixing", {p.a_r, p.a_s, p.a_b}},
                             {"angle_limit_deg", to_deg(p.angle_limit)},
                             {"rate_limit_degps", to_deg(p.rate_limit)}});
  res["servo_time_constant_s"] = v.planes.servo_time_constant;
  if (v.propeller && v.propeller->curves) {
    const auto& p = *v.propeller;
    res["propeller"] = {{"diameter_m", p.diameter},
                        {"position_m", {p.position.x(), p.position.y(), p.position.z()}},
                        {"wake_fraction", p.wake_fraction},
                        {"thrust_deduction", p.thrust_deduction},
                        {"rotation", p.rotation_sign > 0 ? "right" : "left"},
                        {"curves", p.curves->describe()}};
  }
  if (v.sail) {
    const auto& S = *v.sail;
    res["sail"] = {{"leading_edge_root_m", {S.leading_edge_root.x(), S.leading_edge_root.y(), S.leading_edge_root.z()}},
                   {"height_m", S.height},
                   {"chord_m", S.chord},
                   {"thickness_ratio", S.thickness_ratio}};
  }
  const auto& g = v.autopilot;
  res["autopilot_SI"] = {{"Py_radpm", g.Py}, {"Dy_radpmps", g.Dy}, {"Pz_radpm", g.Pz},
                         {"Dz_radpmps", g.Dz}, {"Ptheta", g.Ptheta}, {"Dtheta_s", g.Dtheta},
                         {"Ppsi", g.Ppsi}, {"Dpsi_s", g.Dpsi}};
  res["coefficients"] = v.coefficients_file;
  v.resolved = res;
  return v;
}

Vehicle load_vehicle(const std::string& path) {
  return load_checked(path, parse_vehicle);
}

}  // namespace freerun
