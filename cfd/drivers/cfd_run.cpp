#include "cfd/drivers/cfd_run.hpp"

#include "cfd/drivers/binary_io.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cfd/mesh/mesh_io.hpp"
#include "cfd/models/trip_wire.hpp"
#include "cfd/numerics/rotating_frame.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd {

namespace fs = std::filesystem;

namespace {

struct Checkpoint {
  static constexpr std::uint64_t magic = 0x66726565636b7031ull;  // "freeckp1"
};

using binary::put;
template <class T>
bool get(std::istream& in, std::vector<T>& v, std::size_t expect) {
  return binary::get_exact(in, v, expect);
}

}  // namespace

CaseFields make_case_fields(const CfdCase& c, const FvMesh& fm, bool earth_frame) {
  const Mesh& mesh = fm.mesh();
  const int ni = mesh.n_internal_faces();
  const Vec3 Uinf = earth_frame ? Vec3::Zero() : Vec3(c.speed * c.flow_direction);
  CaseFields out;
  FlowState& st = out.state;
  st.U = VectorField("U", mesh, Uinf);
  std::optional<RotatingFrame> frame;
  if (c.rotating_frame) {
    frame = RotatingFrame{c.rotating_frame->omega(), c.rotating_frame->axis_point};
    for (int cc = 0; cc < mesh.n_cells; ++cc) st.U.c[cc] = frame->relative_velocity(mesh.C[cc], Uinf);
  }
  st.p = ScalarField("p", mesh, 0.0);
  const double kinf = 1.5 * std::pow(c.turbulence_intensity * c.speed, 2);
  const double winf = kinf / std::max(c.viscosity_ratio * c.nu, 1e-300);
  ScalarField k("k", mesh, kinf), w("omega", mesh, winf);
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    PhysicalBc bc = PhysicalBc::symmetry;
    for (const auto& [name, b] : c.boundaries)
      if (name == mesh.patches[p].name) bc = b;
    BcKind u = BcKind::symmetry, pp = BcKind::symmetry, t = BcKind::symmetry;
    switch (bc) {
      case PhysicalBc::velocity_inlet: u = BcKind::fixed_value, pp = BcKind::zero_gradient, t = BcKind::fixed_value; break;
      case PhysicalBc::pressure_outlet: u = BcKind::inlet_outlet, pp = BcKind::fixed_value, t = BcKind::inlet_outlet; break;
      case PhysicalBc::far_field: u = BcKind::inlet_outlet, pp = BcKind::fixed_value, t = BcKind::inlet_outlet; break;
      case PhysicalBc::freestream:
        u = BcKind::freestream_velocity, pp = BcKind::freestream_pressure, t = BcKind::inlet_outlet;
        break;
      case PhysicalBc::no_slip_wall: u = BcKind::fixed_value, pp = BcKind::zero_gradient, t = BcKind::zero_gradient; break;
      case PhysicalBc::cyclic: u = pp = t = BcKind::cyclic; break;
      default: break;
    }
    if (bc == PhysicalBc::no_slip_wall) out.walls.push_back(static_cast<int>(p));
    st.U.patch_bc[p] = u;
    st.p.patch_bc[p] = pp;
    k.patch_bc[p] = w.patch_bc[p] = t;
    for (int f = mesh.patches[p].start; f < mesh.patches[p].start + mesh.patches[p].size; ++f) {
      // in a rotating frame the inflow is absolute, U_r = U - Omega x r; walls turn with the frame
      st.U.fixed[f - ni] = bc == PhysicalBc::no_slip_wall ? Vec3::Zero()
                           : frame                        ? frame->relative_velocity(mesh.Cf[f], Uinf)
                                                          : Uinf;
      st.p.fixed[f - ni] = 0.0;
      k.fixed[f - ni] = kinf;
      w.fixed[f - ni] = winf;
    }
  }
  if (c.turbulence == "kOmegaSST") {
    SstSettings ss;
    ss.nu = c.nu;
    ss.wall = sst_wall_treatment_from_string(c.wall_treatment, nullptr);
    ss.div_scheme = c.div_turbulence;
    ss.grad = c.grad_turbulence;
    ss.alpha = c.alpha_turbulence;
    ss.solver = c.turbulence_solver;
    ss.nonorthogonal_correction = c.flow.nonorthogonal_correction;
    auto m = std::make_unique<SstModel>(fm, ss, k, w);
    out.sst = m.get();
    out.turbulence = std::move(m);
  } else if (c.turbulence == "SSGLRR-omega") {
    SsgLrrSettings rs;
    rs.nu = c.nu;
    rs.div_scheme = c.div_turbulence;
    rs.grad = c.grad_turbulence;
    rs.alpha = c.alpha_turbulence;
    rs.solver = c.turbulence_solver;
    rs.nonorthogonal_correction = c.flow.nonorthogonal_correction;
    auto m = std::make_unique<SsgLrrModel>(fm, rs, k, w);
    out.rsm = m.get();
    out.turbulence = std::move(m);
  } else {
    out.turbulence = std::make_unique<LaminarModel>(mesh, c.nu);
  }
  return out;
}

double wedge_scale(const Mesh& m) {
  const auto s = wedge_sector(m);
  return s ? s->sectors : 1.0;
}


RunSummary run_case(const CfdCase& c, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Mesh mesh = load_case_mesh(c);
  check_case_against_mesh(c, mesh);
  FvMesh fm(mesh, c.flow.corrections);
  CaseFields fields = make_case_fields(c, fm, false);
  FlowState& st = fields.state;
  std::unique_ptr<TurbulenceModel>& turb = fields.turbulence;
  SstModel* sst = fields.sst;
  SsgLrrModel* rsm = fields.rsm;
  IncompressibleFlow flow(fm, c.flow, *turb);
  std::unique_ptr<TripWire> trip;
  if (c.trip_wire) {
    TripWireGeometry g;
    g.patch = mesh.find_patch(c.trip_wire->patch);
    g.point = c.trip_wire->position;
    g.normal = c.flow_direction;
    g.diameter = c.trip_wire->diameter;
    g.drag_coefficient = c.trip_wire->drag_coefficient;
    trip = std::make_unique<TripWire>(mesh, g, c.file);
    flow.add_source(trip.get());
  }
  std::unique_ptr<RotatingFrameSource> srf;
  if (c.rotating_frame) {
    srf = std::make_unique<RotatingFrameSource>(RotatingFrame{c.rotating_frame->omega(), c.rotating_frame->axis_point});
    flow.add_source(srf.get());
  }
  flow.initialise(st);
  if (c.initial_field == "potential" && !o.restart) flow.potential_initialise(st, Vec3(c.speed * c.flow_direction), 3);
  fs::create_directories(c.output_dir);
  const std::string ckp = c.output_dir + "/checkpoint.bin";
  int start_it = 0;
  if (o.restart) {
    std::ifstream in(ckp, std::ios::binary);
    std::uint64_t magic = 0;
    in.read(reinterpret_cast<char*>(&magic), sizeof magic);
    std::int64_t it = 0;
    double time = 0;
    in.read(reinterpret_cast<char*>(&it), sizeof it);
    in.read(reinterpret_cast<char*>(&time), sizeof time);
    bool ok = in && magic == Checkpoint::magic && get(in, st.U.c, mesh.n_cells) && get(in, st.p.c, mesh.n_cells) &&
              get(in, st.phi, mesh.n_faces());
    std::vector<double> tmp;
    if (ok && sst) {
      ok = get(in, sst->k().c, mesh.n_cells) && get(in, sst->omega().c, mesh.n_cells) && get(in, tmp, mesh.n_cells);
      if (ok) sst->set_nut(tmp);
    }
    if (ok && rsm) {
      for (auto& r : rsm->R()) ok = ok && get(in, r.c, mesh.n_cells);
      ok = ok && get(in, rsm->omega().c, mesh.n_cells);
    }
    if (ok && c.transient) ok = get(in, st.U_old, st.U_old.size()) || true;
    if (!ok) throw InputError(ckp, "", "a checkpoint of this case and mesh", "an unreadable or mismatched file");
    st.iteration = static_cast<int>(it);
    st.time = time;
    start_it = st.iteration;
    update_boundary(mesh, fm.face_patch(), st.U, st.phi);
    update_boundary(mesh, fm.face_patch(), st.p, st.phi);
    if (sst) sst->refresh_boundaries(st);
    if (rsm) rsm->refresh(st);
  }
  // histories (restart: keep rows up to the checkpoint)
  auto trim = [&](const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> keep;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (header) {
        keep.push_back(line);
        header = false;
        continue;
      }
      if (std::stoi(line.substr(0, line.find(','))) <= start_it) keep.push_back(line);
    }
    std::ofstream out(path);
    for (const auto& l : keep) out << l << '\n';
  };
  std::vector<int> fpatches;
  for (const auto& n : c.force_patches) fpatches.push_back(mesh.find_patch(n));
  ForceReference ref;
  ref.rho = c.rho;
  ref.speed = c.speed;
  ref.area = c.reference_area;
  ref.length = c.reference_length;
  ref.point = c.reference_point;
  ref.R_BM = mesh_to_body(c);
  ref.wedge = wedge_sector(mesh);
  // one sector of Z with cyclic sides: the whole wheel's axial force and moment about the axis
  if (c.cyclic) ref.wedge = WedgeSector{c.cyclic->axis_point, c.cyclic->axis, double(c.cyclic->sectors)};
  const double sector_count = ref.wedge ? ref.wedge->sectors : 1.0;
  const double q = 0.5 * c.rho * c.speed * c.speed;
  std::ofstream res_csv, frc_csv;
  if (o.restart) {
    trim(c.output_dir + "/residuals.csv");
    trim(c.output_dir + "/forces.csv");
    res_csv.open(c.output_dir + "/residuals.csv", std::ios::app);
    frc_csv.open(c.output_dir + "/forces.csv", std::ios::app);
  } else {
    res_csv.open(c.output_dir + "/residuals.csv");
    frc_csv.open(c.output_dir + "/forces.csv");
    res_csv << (c.transient ? "iteration,time_s," : "iteration,") << "Ux,Uy,Uz,p,continuity" << (sst ? ",omega,k" : rsm ? ",omega,R" : "") << '\n';
    frc_csv << (c.transient ? "iteration,time_s" : "iteration");
    for (const auto& n : c.force_patches)
      for (const char* part : {"pressure", "viscous", "total"}) {
        for (const char* ax : {"X", "Y", "Z"}) frc_csv << ',' << n << '_' << part << '_' << ax << "_N";
        for (const char* ax : {"K", "M", "N"}) frc_csv << ',' << n << '_' << part << '_' << ax << "_Nm";
      }
    for (const auto& n : c.force_patches) frc_csv << ',' << n << "_CX," << n << "_CY," << n << "_CZ," << n << "_CK," << n << "_CM," << n << "_CN";
    if (trip) frc_csv << ",trip_wire_X_N,trip_wire_Y_N,trip_wire_Z_N,trip_wire_K_Nm,trip_wire_M_Nm,trip_wire_N_Nm";
    frc_csv << '\n';
  }
  res_csv << std::setprecision(10);
  frc_csv << std::setprecision(12);
  {
    nlohmann::json side;
    side["freerun"] = "cfd_forces";
    side["version"] = version();
    side["case"] = c.resolved;
    side["case_file"] = c.file;
    side["mesh"] = {{"cells", mesh.n_cells}, {"faces", mesh.n_faces()}, {"wedge_scale", sector_count}};
    if (ref.wedge)
      side["mesh"]["wedge_forces"] = "the full revolution's: the sector's force along the axis and its moment about it, "
                                     "times the sector count; no lateral force or pitching/yawing moment";
    side["reference"] = {{"density_kgpm3", c.rho}, {"speed_mps", c.speed}, {"area_m2", c.reference_area},
                         {"length_m", c.reference_length}, {"dynamic_pressure_Pa", q}};
    side["columns"] = "forces.csv: body axes (x forward, y starboard, z down); coefficients F/(q A), M/(q A L)";
    if (trip)
      side["trip_wire"] = {{"cells", trip->cells()},
                           {"frontal_area_m2", trip->frontal_area() * sector_count},
                           {"columns", "trip_wire_*: the wire's drag, on the body; not in the patches' columns, in the "
                                       "convergence monitor's force"}};
    std::ofstream(c.output_dir + "/forces.json") << side.dump(2) << '\n';
  }
  auto write_checkpoint = [&]() {
    const std::string tmp = ckp + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary);
      const std::uint64_t magic = Checkpoint::magic;
      const std::int64_t it = st.iteration;
      out.write(reinterpret_cast<const char*>(&magic), sizeof magic);
      out.write(reinterpret_cast<const char*>(&it), sizeof it);
      out.write(reinterpret_cast<const char*>(&st.time), sizeof st.time);
      put(out, st.U.c);
      put(out, st.p.c);
      put(out, st.phi);
      if (sst) {
        put(out, sst->k().c);
        put(out, sst->omega().c);
        put(out, sst->nut());
      }
      if (rsm) {
        for (const auto& r : rsm->R()) put(out, r.c);
        put(out, rsm->omega().c);
      }
    }
    fs::rename(tmp, ckp);
  };
  // the frame's largest speed, |Omega| r_max, for the divergence check
  double srf_speed = 0;
  if (srf)
    for (int cc = 0; cc < mesh.n_cells; ++cc)
      srf_speed = std::max(srf_speed, srf->frame().omega.cross(mesh.C[cc] - srf->frame().axis_point).norm());
  RunSummary sum;
  sum.n_cells = mesh.n_cells;
  std::vector<double> force_history;
  const int last = o.max_iterations_override >= 0 ? o.max_iterations_override : c.iterations;
  const std::clock_t cpu0 = std::clock();
  const auto iterations_cpu = [&] { return double(std::clock() - cpu0) / CLOCKS_PER_SEC; };
  for (int it = start_it + 1; it <= last; ++it) {
    const IterationResiduals r = c.transient ? flow.pimple_step(st) : flow.simple_iteration(st);
    // divergence check
    const double umax = 100 * std::max(c.speed, 1e-12) + (srf ? 100 * srf_speed : 0.0);
    for (int cc = 0; cc < mesh.n_cells; ++cc) {
      std::string bad;
      if (!std::isfinite(st.U.c[cc].squaredNorm()) || st.U.c[cc].norm() > umax) bad = "U";
      else if (!std::isfinite(st.p.c[cc])) bad = "p";
      else if (sst && (!std::isfinite(sst->k().c[cc]) || !std::isfinite(sst->omega().c[cc]))) bad = "k/omega";
      else if (rsm && (!std::isfinite(rsm->R()[0].c[cc] + rsm->R()[1].c[cc] + rsm->R()[2].c[cc] + rsm->R()[3].c[cc] +
                                      rsm->R()[4].c[cc] + rsm->R()[5].c[cc]) ||
                       !std::isfinite(rsm->omega().c[cc])))
        bad = "R/omega";
      if (!bad.empty()) {
        std::ostringstream msg;
        msg << "diverged at iteration " << it << ": field " << bad << " in cell " << cc << " at (" << mesh.C[cc].x()
            << ", " << mesh.C[cc].y() << ", " << mesh.C[cc].z() << ") m; |U| = " << st.U.c[cc].norm()
            << " m/s; " << (fs::exists(ckp) ? "last good checkpoint kept in " + ckp : std::string("no checkpoint written yet"));
        sum.status = RunStatus::diverged;
        sum.message = msg.str();
        sum.iterations = it;
        sum.iterations_cpu_s = iterations_cpu();
        return sum;
      }
    }
    const auto nueff = turb->nu_eff_faces();
    sum.forces.clear();
    for (int pi : fpatches) sum.forces.push_back(patch_forces(fm, st, nueff, pi, ref));
    res_csv << it;
    if (c.transient) res_csv << ',' << st.time;
    res_csv << ',' << r.U.x() << ',' << r.U.y() << ',' << r.U.z() << ',' << r.p << ',' << r.continuity;
    for (const auto& [n, v] : r.turbulence) res_csv << ',' << v;
    res_csv << '\n';
    frc_csv << it;
    if (c.transient) frc_csv << ',' << st.time;
    for (const auto& f : sum.forces) {
      for (const auto& [F, M] : {std::pair{f.pressure_N, f.pressure_moment_Nm}, std::pair{f.viscous_N, f.viscous_moment_Nm},
                                 std::pair{f.total_N(), f.total_moment_Nm()}})
        frc_csv << ',' << F.x() << ',' << F.y() << ',' << F.z() << ',' << M.x() << ',' << M.y() << ',' << M.z();
    }
    for (const auto& f : sum.forces) {
      const Vec3 F = f.total_N() / (q * c.reference_area), M = f.total_moment_Nm() / (q * c.reference_area * c.reference_length);
      frc_csv << ',' << F.x() << ',' << F.y() << ',' << F.z() << ',' << M.x() << ',' << M.y() << ',' << M.z();
    }
    double Ftot = 0;
    if (trip) {
      const auto [F, M] = trip->force_on_wire(mesh, st, ref);
      frc_csv << ',' << F.x() << ',' << F.y() << ',' << F.z() << ',' << M.x() << ',' << M.y() << ',' << M.z();
      sum.trip_wire_N = F;
      Ftot += F.x();
    }
    frc_csv << '\n';
    for (const auto& f : sum.forces) Ftot += f.total_N().x();
    force_history.push_back(Ftot);
    double dF = 1e300;
    if (static_cast<int>(force_history.size()) > c.force_window && c.force_window > 0) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = force_history.size() - c.force_window; i < force_history.size(); ++i)
        lo = std::min(lo, force_history[i]), hi = std::max(hi, force_history[i]);
      dF = (hi - lo) / std::max(std::abs(Ftot), 1e-300);
    }
    double rmax = std::max(r.U.maxCoeff(), r.p);
    for (const auto& [n, v] : r.turbulence) rmax = std::max(rmax, v);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o.quiet && (it % std::max(c.progress_interval, 1) == 0 || it == last)) {
      const double per = elapsed / std::max(1, it - start_it);
      std::printf("iter %6d  res U %.2e p %.2e", it, std::max(r.U.x(), std::max(r.U.y(), r.U.z())), r.p);
      for (const auto& [n, v] : r.turbulence) std::printf(" %s %.2e", n.c_str(), v);
      std::printf("  X %.5g N  dX/X %.1e  left <= %.0f s\n", Ftot, dF == 1e300 ? 0.0 : dF, per * (last - it));
      std::fflush(stdout);
    }
    sum.iterations = it;
    if (c.checkpoint_interval > 0 && it % c.checkpoint_interval == 0) write_checkpoint();
    if (!c.transient && (rmax < c.residual_tolerance || dF < c.force_tolerance)) {
      sum.status = RunStatus::converged;
      sum.message = rmax < c.residual_tolerance ? "residuals below tolerance" : "force change below tolerance";
      break;
    }
  }
  sum.iterations_cpu_s = iterations_cpu();
  write_checkpoint();
  res_csv.flush();
  frc_csv.flush();
  if (c.write_vtk) {
    std::vector<VtkCellField> fl;
    VtkCellField U{"U", 3, {}}, p{"p", 1, {}};
    for (const auto& u : st.U.c) U.values.insert(U.values.end(), {u.x(), u.y(), u.z()});
    p.values = st.p.c;
    fl.push_back(U);
    fl.push_back(p);
    if (sst) fl.push_back({"nut", 1, sst->nut()});
    if (rsm) {
      fl.push_back({"nut", 1, rsm->nut()});
      for (const auto& r : rsm->R()) fl.push_back({r.name, 1, r.c});
    }
    write_vtk(mesh, c.output_dir + "/fields.vtk", fl);
  }
  {
    // Wall data per no-slip wall face at the end of the run: the wall shear as the force
    // integration takes it, the friction velocity and the y+ of the wall-adjacent cell centre
    // from it (u_tau y_P / nu; the k-based y+ that switches the wall treatment beside it), and
    // the pressure coefficient of the face pressure the force integration takes,
    // c_p = p / (U^2/2) with the far field's p = 0.
    std::ofstream wall(c.output_dir + "/wall.csv");
    wall << "patch,face,x_m,y_m,z_m,yP_m,tau_w_m2ps2,cf,yplus,yplus_k,cp\n" << std::setprecision(9);
    const auto nueff = turb->nu_eff_faces();
    const auto ypk = sst ? sst->wall_yplus() : std::vector<double>(mesh.n_faces() - mesh.n_internal_faces(), 0.0);
    const int ni = mesh.n_internal_faces();
    const double q0 = 0.5 * c.speed * c.speed;
    for (int pi : fields.walls) {
      const Patch& p = mesh.patches[pi];
      for (int f = p.start; f < p.start + p.size; ++f) {
        const int k = f - ni;
        const Vec3 n = mesh.Sf[f] / mesh.magSf[f];
        Vec3 du = st.U.c[mesh.owner[f]] - st.U.b[k];
        du -= du.dot(n) * n;
        const double yP = fm.boundary_distance()[k], tau = nueff[f] * du.norm() / yP;
        wall << p.name << ',' << f << ',' << mesh.Cf[f].x() << ',' << mesh.Cf[f].y() << ',' << mesh.Cf[f].z() << ','
             << yP << ',' << tau << ',' << tau / std::max(q0, 1e-300) << ',' << std::sqrt(tau) * yP / c.nu << ','
             << ypk[k] << ',' << st.p.b[k] / std::max(q0, 1e-300) << '\n';
      }
    }
  }
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sum.status != RunStatus::converged) sum.message = "iteration limit reached without convergence";
  return sum;
}

}  // namespace freerun::cfd
