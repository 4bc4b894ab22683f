#include "cfd/openfoam/openfoam_captive.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "cfd/openfoam/captive_path.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/foam_forces.hpp"
#include "cfd/openfoam/snappy_mesh.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/json_input.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/units.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd::openfoam {
namespace {

namespace fs = std::filesystem;
using namespace freerun::identification;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first FOAM FATAL message of the case's logs ("" if none), a few lines of it.
std::string fatal_message(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("log.", 0) != 0) continue;
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.find("FOAM FATAL") == std::string::npos) continue;
      std::string msg = f + ": " + line;
      int more = 0;
      while (more < 4 && std::getline(in, line)) {
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        msg += " | " + line;
        ++more;
      }
      return msg;
    }
  }
  return "";
}

/// The last "ClockTime = X s" of a solver log, or -1.
double clock_time(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  double t = -1;
  while (std::getline(in, line)) {
    const auto k = line.find("ClockTime = ");
    if (k != std::string::npos) t = std::atof(line.c_str() + k + 12);
  }
  return t;
}

Vec3 interpolate(const std::vector<double>& t, const std::vector<Vec3>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * v[k - 1] + w * v[k];
}

std::string collect_command(std::string c) {
  if (c.empty()) return "freerun cfd captive ... --collect";
  const auto k = c.find(" --write-only");
  if (k != std::string::npos) c.erase(k, 13);
  return c + " --collect";
}

std::string exit_text(int code) {
  if (code == 136) return "exit 136: floating-point exception (SIGFPE), the solution diverged";
  if (code > 128) return "exit " + std::to_string(code) + ": killed by signal " + std::to_string(code - 128);
  return "exit " + std::to_string(code);
}

std::string mesh_label(const RevolutionMeshSpec& s, const std::string& level) {
  return s.hull + "-" + level + "-" + (s.topology == "wedge" ? "wedge" : "full" + std::to_string(s.cells_theta));
}

}  // namespace

CaseOutcome collect_case(const std::string& case_dir, const CaptiveRecord& meta) {
  CaseOutcome out;
  const fs::path dir(case_dir);
  auto fail = [&](const std::string& why) {
    out.ok = false;
    out.reason = why;
    return out;
  };
  if (!fs::exists(dir / "case.json")) return fail("no case at " + dir.string() + " (no case.json): write it first");
  nlohmann::json cj;
  try {
    cj = load_json_file((dir / "case.json").string());
  } catch (const std::exception& e) {
    return fail(std::string("unreadable case.json: ") + e.what());
  }
  if (cj.value("freerun", "") != "openfoam_case" || !cj.contains("test") || !cj.contains("case_id"))
    return fail((dir / "case.json").string() + ": not a case written by freerun's OpenFOAM backend");
  if (cj["test"] != test_entry(meta.run))
    return fail("the case was written for another test (" + cj["test"].dump() + "); write the campaign again");
  const std::string id = cj["case_id"];
  if (!fs::exists(dir / "freerun-status"))
    return fail("not run: no freerun-status (run.sh has not run, or is still running)");
  std::string status = read_text(dir / "freerun-status");
  const auto ki = status.find("case_id="), ke = status.find(" exit=");
  if (ki == std::string::npos || ke == std::string::npos) return fail("unreadable freerun-status: '" + status + "'");
  const std::string run_id = status.substr(ki + 8, ke - ki - 8);
  const int exit_code = std::atoi(status.c_str() + ke + 6);
  if (run_id != id)
    return fail("stale results: they come from an earlier version of the case (id " + run_id + ", case " + id +
                "); run run.sh again");
  const std::string fatal = fatal_message(dir);
  if (exit_code != 0)
    return fail("OpenFOAM run failed (" + exit_text(exit_code) + ")" + (fatal.empty() ? "" : ": " + fatal));
  if (!fatal.empty()) return fail("OpenFOAM reported an error: " + fatal);

  const bool snappy = cj["mesh"].contains("snappy_spec");
  int cells = cj["mesh"].value("cells", 0);
  if (snappy) {
    const std::string missed = missed_parts(cj.value("walls", std::vector<std::string>{"hull"}),
                                            cj["mesh"].value("min_patch_faces", 1), case_dir);
    if (!missed.empty()) return fail(missed);
    cells = checkmesh_cells(case_dir);
    if (cells <= 0) return fail("no cell count in " + (dir / "log.checkMesh").string() + ": the mesh was not checked");
  }

  ForceHistory h;
  try {
    h = read_force_history(case_dir);
  } catch (const FoamError& e) {
    return fail(e.what());
  }
  if (fs::last_write_time(h.force_file) < fs::last_write_time(dir / "freerun-started"))
    return fail(h.force_file + " is older than the run's start: stale postProcessing output");

  const std::string solver = cj.value("solver", std::string("simpleFoam"));
  const bool transient = solver == "pimpleFoam";
  const double end_time = cj["end_time"];
  const double dt = cj["delta_t"];
  const double rho = cj["density_kgpm3"];
  const double U = meta.run.speed, L = meta.reference_length;
  const double q_ref = 0.5 * rho * U * U * L * L;
  for (std::size_t i = 0; i < h.time.size(); ++i) {
    const double F = h.force[i].norm(), M = h.moment[i].norm();
    if (!std::isfinite(F) || !std::isfinite(M) || F > 1e3 * q_ref || M > 1e3 * q_ref * L) {
      std::ostringstream s;
      s << "diverged: force " << F << " N, moment " << M << " N m at " << (transient ? "t = " : "iteration ")
        << h.time[i] << (transient ? " s" : "") << " (bound 1000 x rho/2 U^2 L^2 = " << 1e3 * q_ref << " N)";
      return fail(s.str());
    }
  }
  const fs::path solver_log = dir / ("log." + solver);
  const std::string log_text = read_text(solver_log);
  const bool converged = log_text.find("solution converged in") != std::string::npos;
  if (h.time.back() < end_time - 0.5 * dt && !(converged && !transient)) {
    std::ostringstream s;
    s << "ended early: forces end at " << (transient ? "t = " : "iteration ") << h.time.back() << " of " << end_time
      << " (see " << solver_log.string() << ")";
    return fail(s.str());
  }
  const nlohmann::json numerics = cj["numerics"];
  double settled = 0;
  if (!transient) {
    const int window = numerics.value("force_window", 100);
    const double tol = numerics.value("force_tolerance", 1e-3);
    const Vec3 last = h.force.back();
    const double ref = std::max(last.norm(), 1e-12 * q_ref);
    for (std::size_t i = h.time.size(); i-- > 0 && h.time[i] > h.time.back() - window;)
      settled = std::max(settled, (h.force[i] - last).norm() / ref);
    if (h.time.back() < window) settled = 1;
    if (settled > tol) {
      std::ostringstream s;
      s << "not converged: the force changed by " << 100 * settled << " % over the last " << window
        << " iterations (tolerance " << 100 * tol << " %), after " << h.time.back() << " iterations";
      return fail(s.str());
    }
  }

  CaptiveRecord r = meta;
  r.producer = {{"name", "openfoam"},
                {"version", "v1912"},
                {"solver", cj["solver"]},
                {"case", fs::absolute(dir).lexically_normal().string()},
                {"case_id", id},
                {"mesh", cj["mesh"]},
                {"walls", cj.value("walls", nlohmann::json::array({"hull"}))},
                {"np", cj["np"]},
                {"numerics", numerics},
                {"freerun_version", version()},
                {"clock_time_s", clock_time(solver_log)}};
  if (snappy) {
    r.producer["mesh"]["cells"] = cells;
    if (cj.contains("plane_deflection_deg")) r.producer["plane_deflection_deg"] = cj["plane_deflection_deg"];
    if (cj.contains("plane_stock_x_m")) r.producer["plane_stock_x_m"] = cj["plane_stock_x_m"];
  }
  const std::vector<std::string> walls = cj.value("walls", std::vector<std::string>{"hull"});
  if (walls.size() > 1) {
    // the force on each part at the end of the run (steady: the converged force), body
    // axes, moments about the reference point; the record's tau is their sum
    nlohmann::json parts = nlohmann::json::object();
    Vec3 sumF = Vec3::Zero();
    for (const auto& w : walls) {
      ForceHistory hp;
      try {
        hp = read_force_history(case_dir, "forces_" + w);
      } catch (const FoamError& e) {
        return fail(e.what());
      }
      const Vec3 F = R_BM() * hp.force.back(), M = R_BM() * hp.moment.back();
      const Vec3 Fp = R_BM() * hp.pressure_force.back(), Fv = R_BM() * hp.viscous_force.back();
      sumF += hp.force.back();
      parts[w] = {{"X_N", F.x()}, {"Y_N", F.y()}, {"Z_N", F.z()}, {"K_Nm", M.x()}, {"M_Nm", M.y()}, {"N_Nm", M.z()},
                  {"X_pressure_N", Fp.x()}, {"X_viscous_N", Fv.x()}, {"at", hp.time.back()}};
    }
    if ((sumF - h.force.back()).norm() > 1e-6 * std::max(1.0, h.force.back().norm()))
      return fail("the forces of the parts do not add up to the total (" + std::to_string(sumF.norm()) + " vs " +
                  std::to_string(h.force.back().norm()) + " N)");
    r.producer["part_forces_body_axes"] = parts;
    r.producer["part_forces_note"] = "end of the run, body axes (x forward, y starboard, z down), moments about the "
                                     "reference point; the record holds their sum";
  }
  const bool wedge = cj["mesh"].value("wedge", false);
  const double wedge_scale = wedge ? 360.0 / cj["mesh"].value("wedge_angle_deg", 360.0) : 1.0;
  if (transient) {
    r.producer["forces"] = "moving mesh (solidBody, tabulated6DoFMotion) in the carriage frame; forces rotated "
                           "into the body axes of each instant, moments about the moving reference point, "
                           "interpolated linearly to the sample times";
  } else {
    r.producer["forces"] = "steady " + solver +
                           (solver == "SRFSimpleFoam" ? " in the frame turning with the arm (body-fixed axes)" : "") +
                           ": the converged force (settled to " +
                           std::to_string(100 * settled) + " % over the last window) at every sample time" +
                           (wedge ? "; wedge: X scaled by 360 / wedge angle, Y Z K M N zero by axisymmetry" : "");
    r.producer["iterations"] = h.time.back();
  }
  const Mat3 D = R_BM();
  const auto refj = cj["reference_point_mesh_m"];
  const Vec3 ref_mesh(refj[0], refj[1], refj[2]);
  std::unique_ptr<CaptivePath> path;
  if (transient) path = std::make_unique<CaptivePath>(meta.run, end_time + dt);
  const std::size_t n = meta.run.sample_count();
  r.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = r.samples[i];
    s.t = meta.run.sample_time(i);
    const PrescribedMotion m = prescribed_motion(meta.run, s.t);
    s.nu = m.nu;
    s.nu_dot = m.nu_dot;
    s.delta_r = m.delta_r;
    s.delta_s = m.delta_s;
    s.delta_b = m.delta_b;
    s.eta = m.eta;
    Vec3 F, M;
    if (transient) {
      const CarriagePose p = path->pose(s.t);
      const Vec3 Fm = interpolate(h.time, h.force, s.t);
      const Vec3 Mm = interpolate(h.time, h.moment, s.t);
      const Vec3 shift = D * p.X_C;  // reference point displacement, mesh axes
      const Mat3 R_BC = p.R_CB().transpose();
      F = R_BC * D * Fm;
      M = R_BC * D * (Mm - shift.cross(Fm));
      (void)ref_mesh;
    } else {
      F = D * h.force.back();
      M = D * h.moment.back();
      if (wedge) {
        F = Vec3(F.x() * wedge_scale, 0, 0);
        M = Vec3::Zero();
      }
    }
    s.tau.head<3>() = F;
    s.tau.tail<3>() = M;
  }
  out.ok = true;
  out.record = std::move(r);
  return out;
}

CampaignSummary run_captive_campaign(const CaptiveCfdOptions& o, std::ostream& log, const FoamNumerics& numerics_in) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError("", "freerun cfd captive", "valid options", why);
  const CaptiveProgramme prog = load_programme(o.programme);
  const Vehicle veh = load_vehicle(o.vehicle);
  Diagnostics d;
  check_programme_against_vehicle(prog, veh, d);
  const std::string mesh_file =
      o.mesh.empty() ? (fs::path(o.vehicle).parent_path() / "cfd-mesh.json").string() : o.mesh;
  if (veh.name != prog.vehicle)
    d.add(o.programme, "/vehicle", "the vehicle of " + o.vehicle + " ('" + veh.name + "')", "'" + prog.vehicle + "'");
  if (std::abs(veh.reference_length - prog.reference_length) > 1e-9 * veh.reference_length)
    d.add(o.programme, "/reference_length_m", "the reference length of " + o.vehicle + " (" +
          format_number(veh.reference_length) + " m)", format_number(prog.reference_length) + " m");
  if (std::abs(prog.reference_point.aft_of_nose - veh.nose_x) > 1e-6 * veh.reference_length)
    d.add(o.programme, "/reference_point_aft_of_nose_m",
          "the body-axis origin of " + o.vehicle + " (" + format_number(veh.nose_x) + " m aft of the nose)",
          format_number(prog.reference_point.aft_of_nose) + " m");
  if (prog.reference_point.y != 0 || prog.reference_point.z != 0)
    d.add(o.programme, "/reference_point_offset_m", "a reference point on the hull axis ([0, 0])",
          "[" + format_number(prog.reference_point.y) + ", " + format_number(prog.reference_point.z) + "]");
  const bool snappy = fs::exists(mesh_file) && is_snappy_mesh_spec(mesh_file);
  SnappyMeshSpec sspec;
  if (snappy) sspec = read_snappy_mesh_spec(mesh_file);
  // the cruciform mixing of the vehicle: plane angle = a_r delta_r + a_s delta_s
  std::map<std::string, const ControlPlane*> plane_of;
  for (const auto& p : veh.planes.planes) plane_of[p.name] = &p;
  bool deflected = false;
  for (const auto& run : prog.runs) deflected = deflected || run.delta_r != 0 || run.delta_s != 0;
  if (deflected && snappy && sspec.stern_planes) {
    for (const auto& n : suboff_plane_names())
      if (!plane_of.count(n))
        d.add(o.vehicle, "/stern", "a cruciform stern (\"configuration\": \"cruciform\") with plane '" + n +
              "' to mix the deflections of the programme", "no such plane");
  }
  for (std::size_t i = 0; i < prog.runs.size(); ++i) {
    const std::string r = unsupported_reason(prog.runs[i], snappy && sspec.stern_planes);
    if (!r.empty()) d.add(o.programme, "run '" + prog.runs[i].name + "'", "a test the OpenFOAM backend can run", r);
  }
  if (!fs::exists(mesh_file))
    d.add(mesh_file, "", "a body-of-revolution mesh spec (\"cfd_mesh\"; --mesh)", "no such file");
  if (snappy && veh.hull.form != sspec.hull)
    d.add(mesh_file, "/hull", "the hull of " + o.vehicle + " ('" + veh.hull.form + "')", "'" + sspec.hull + "'");
  d.throw_if_any();
  const RevolutionMeshSpec spec = snappy ? RevolutionMeshSpec{} : read_revolution_mesh_spec(mesh_file);
  const MeshLevel level = mesh_level_from_string(o.level, mesh_file);
  if (!snappy) {
    const double Lh = make_hull(spec.hull)->length();
    if (std::abs(Lh - veh.hull.length) > 1e-3 * Lh)  // SUBOFF: 4.3561 m analytic vs 4.356 m
      d.add(mesh_file, "/hull", "the hull of " + o.vehicle + " (" + veh.hull.form + ", " +
            format_number(veh.hull.length) + " m)", "'" + spec.hull + "', " + format_number(Lh) + " m long");
    d.throw_if_any();
  }
  FoamNumerics numerics = numerics_in;
  if (!o.settings.empty()) numerics = read_foam_numerics(o.settings);
  if (o.settings.empty() || !load_json_file(o.settings).contains("kinematic_viscosity_m2ps")) {
    // the viscosity the mesh's first cell was sized with
    const auto j = load_json_file(mesh_file);
    if (j.is_object() && j.contains("first_cell") && j["first_cell"].contains("kinematic_viscosity_m2ps"))
      numerics.kinematic_viscosity = j["first_cell"]["kinematic_viscosity_m2ps"].get<double>();
  }
  const bool run_here = !o.write_only && !o.collect;
  FoamInstallation foam;
  if (run_here) foam = require_openfoam(o.np > 1);

  const fs::path out(o.out);
  CampaignSummary sum;
  sum.runs = prog.runs.size();
  std::map<std::string, std::string> case_of;
  for (const auto& run : prog.runs) case_of[run.name] = (out / "cases" / run.name).string();

  if (!o.collect) {
    fs::create_directories(out / "cases");
    std::map<std::string, std::pair<std::string, int>> meshes;  // label -> polyMesh dir, cells
    nlohmann::json provenance = {{"programme", fs::absolute(o.programme).lexically_normal().string()},
                                 {"vehicle", fs::absolute(o.vehicle).lexically_normal().string()},
                                 {"mesh_spec", fs::absolute(mesh_file).lexically_normal().string()},
                                 {"level", o.level},
                                 {"command", o.command}};
    std::string all = "#!/usr/bin/env bash\n# Every case of the captive campaign '" + prog.name +
                      "', one after the other, written by freerun " + version() +
                      ".\n# Then collect the records with:\n#   " +
                      collect_command(o.command) +
                      "\nset -u\ncd \"$(dirname \"${BASH_SOURCE[0]}\")\"\nfailed=0\n";
    for (const auto& run : prog.runs) {
      if (snappy) {
        FoamCase c;
        c.run = run;
        c.density = prog.density;
        c.reference_point_mesh = Vec3(prog.reference_point.aft_of_nose, 0, 0);
        c.mesh_label = std::string("suboff") + (sspec.sail ? "-sail" : "") + (sspec.stern_planes ? "-planes" : "") +
                       "-snappy-" + o.level;
        c.np = o.np;
        c.numerics = numerics;
        c.snappy = &sspec;
        c.level_shift = level == MeshLevel::coarse ? -1 : level == MeshLevel::fine ? 1 : 0;
        if (sspec.stern_planes && (run.delta_r != 0 || run.delta_s != 0)) {
          const PlaneAngles a = veh.planes.mix(EffectiveAngles{run.delta_r, run.delta_s, 0.0});
          for (int i = 0; i < 4; ++i) {
            const auto* p = plane_of.at(suboff_plane_names()[i]);
            c.plane_deflection[i] = a[static_cast<std::size_t>(p - veh.planes.planes.data())];
          }
        }
        write_foam_case(c, "", case_of[run.name], provenance);
        fs::remove((out / (run.name + ".json")).string());
        fs::remove((out / (run.name + ".csv")).string());
        sum.cases.push_back(case_of[run.name]);
        all += "bash cases/" + run.name + "/run.sh || { echo \"" + run.name + " failed\"; failed=$((failed + 1)); }\n";
        log << run.name << ": snappyHexMesh case " << c.mesh_label << " (parts:";
        for (const auto& w : c.walls()) log << " " << w;
        log << ")\n";
        continue;
      }
      RevolutionMeshSpec s = spec;
      const bool full = needs_full_mesh(run) || spec.topology == "full";
      if (full && s.topology == "wedge") {
        s.topology = "full";
        s.cells_theta = o.cells_theta;
      }
      s = at_level(s, level);
      const std::string label = mesh_label(s, o.level);
      if (!meshes.count(label)) {
        const Mesh m = make_revolution_mesh(s);
        for (const auto& patch : m.patches)
          if (patch.size > 0 && patch.name != "inlet" && patch.name != "outlet" && patch.name != "farfield" &&
              patch.name != "hull" && patch.name != "wedge_neg" && patch.name != "wedge_pos")
            throw FoamError("mesh " + label + ": patch '" + patch.name +
                            "' has no boundary condition in the OpenFOAM backend (it knows inlet, outlet, "
                            "farfield, hull, wedge_neg, wedge_pos)");
        const std::string pm = (out / "meshes" / label).string();
        write_polymesh(m, pm);
        meshes[label] = {pm, m.n_cells};
        log << "mesh " << label << ": " << m.n_cells << " cells\n";
      }
      FoamCase c;
      c.run = run;
      c.density = prog.density;
      c.reference_point_mesh = Vec3(prog.reference_point.aft_of_nose, 0, 0);
      c.wedge = s.topology == "wedge";
      c.wedge_angle = s.wedge_angle;
      c.mesh_label = label;
      c.cells = meshes[label].second;
      c.np = o.np;
      c.numerics = numerics;
      write_foam_case(c, meshes[label].first, case_of[run.name], provenance);
      // a record collected from an earlier version of this case is stale now
      fs::remove((out / (run.name + ".json")).string());
      fs::remove((out / (run.name + ".csv")).string());
      sum.cases.push_back(case_of[run.name]);
      all += "bash cases/" + run.name + "/run.sh || { echo \"" + run.name + " failed\"; failed=$((failed + 1)); }\n";
    }
    all += "echo \"$failed case(s) failed\"\nexit $((failed > 0))\n";
    write_text_atomic((out / "run-all.sh").string(), all);
    log << prog.name << ": " << prog.runs.size() << " OpenFOAM v1912 cases written to " << (out / "cases").string()
        << "\n";
  }
  if (o.write_only) {
    log << "run them with: bash " << (out / "run-all.sh").string() << " (or each cases/<run>/run.sh), then collect "
        << "with --collect\n";
    return sum;
  }
  if (run_here) {
    for (const auto& run : prog.runs) {
      const auto t0 = std::chrono::steady_clock::now();
      log << run.name << ": running " << case_of[run.name] << " ..." << std::flush;
      const int rc = run_script(foam, case_of[run.name], "run.sh", "freerun-run.log");
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      sum.wall_time_s += wall;
      log << " exit " << rc << ", " << wall << " s\n";
    }
  }
  nlohmann::json failed = nlohmann::json::object();
  for (const auto& run : prog.runs) {
    CaptiveRecord meta = identification::record_for(prog, run);
    meta.vehicle = veh.name;
    const CaseOutcome res = collect_case(case_of[run.name], meta);
    const fs::path base = out / run.name;
    if (res.ok) {
      sum.records.push_back(write_record(out.string(), res.record));
      const Vec3 F = res.record.samples.back().tau.head<3>();
      log << run.name << ": record written, X " << F.x() << " N, Y " << F.y() << " N, Z " << F.z() << " N at t = "
          << res.record.samples.back().t << " s\n";
    } else {
      // no wrong record: a record of the same name from an earlier collection goes too
      fs::remove(base.string() + ".json");
      fs::remove(base.string() + ".csv");
      sum.failed.push_back(run.name + ": " + res.reason);
      failed[run.name] = res.reason;
      log << run.name << ": NO RECORD: " << res.reason << "\n";
    }
  }
  nlohmann::json j;
  j["freerun"] = "captive_campaign";
  j["freerun_version"] = version();
  j["programme_file"] = o.programme;
  j["programme"] = prog.resolved;
  j["model"] = "openfoam";
  j["producer"] = {{"name", "openfoam"}, {"version", "v1912"}};
  j["vehicle"] = o.vehicle;
  j["mesh_spec"] = mesh_file;
  j["level"] = o.level;
  j["np"] = o.np;
  j["numerics"] = numerics.to_json();
  nlohmann::json names = nlohmann::json::array();
  for (const auto& p : sum.records) names.push_back(fs::path(p).stem().string());
  j["records"] = names;
  j["failed"] = failed;
  if (run_here) j["wall_time_s"] = sum.wall_time_s;
  write_json_atomic((out / "campaign.json").string(), j);
  return sum;
}

}  // namespace freerun::cfd::openfoam
