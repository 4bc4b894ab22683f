#include "cfd/openfoam/foam_case.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/openfoam/captive_path.hpp"
#include "freerun/content_hash.hpp"
#include "freerun/json_input.hpp"
#include "identification/captive_programme.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/units.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd::openfoam {
namespace {

namespace fs = std::filesystem;
using identification::TestType;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v + 0.0);
  return b;
}
std::string vec(const Vec3& v) { return "(" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + ")"; }

std::string header(const std::string& cls, const std::string& object, const std::string& location = "") {
  std::string s =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  Written by freerun " + std::string(version()) + " for OpenFOAM v1912: literal numbers only\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + cls + ";\n";
  if (!location.empty()) s += "    location    \"" + location + "\";\n";
  return s + "    object      " + object + ";\n}\n\n";
}

struct Field {
  std::string name, cls, dims, internal;
  std::string inlet, outlet, farfield, hull;
};

std::string field_file(const Field& f, bool wedge, const std::vector<std::string>& walls) {
  std::string s = header(f.cls, f.name, "0");
  s += "dimensions      " + f.dims + ";\n\ninternalField   " + f.internal + ";\n\nboundaryField\n{\n";
  s += "    #includeEtc \"caseDicts/setConstraintTypes\"\n";
  s += "    inlet\n    {\n" + f.inlet + "    }\n";
  s += "    outlet\n    {\n" + f.outlet + "    }\n";
  s += "    farfield\n    {\n" + f.farfield + "    }\n";
  for (const auto& w : walls) s += "    " + w + "\n    {\n" + f.hull + "    }\n";
  if (wedge) s += "    wedge_neg\n    {\n        type wedge;\n    }\n    wedge_pos\n    {\n        type wedge;\n    }\n";
  return s + "}\n";
}

void put(const fs::path& p, const std::string& text, std::string& all) {
  fs::create_directories(p.parent_path());
  write_text_atomic(p.string(), text);
  all += p.filename().string() + "\n" + text;
}

std::string solver_dict(const std::string& name, const std::string& solver, double tol, double rel) {
  std::string s = "    " + name + "\n    {\n        solver          " + solver + ";\n";
  s += solver == "GAMG" ? "        smoother        GaussSeidel;\n" : "        smoother        symGaussSeidel;\n";
  return s + "        tolerance       " + num(tol) + ";\n        relTol          " + num(rel) + ";\n    }\n";
}

}  // namespace

nlohmann::json FoamNumerics::to_json() const {
  return {{"steady_iterations", steady_iterations},
          {"residual_p", residual_p},
          {"residual_U", residual_U},
          {"residual_turbulence", residual_turbulence},
          {"force_window", force_window},
          {"force_tolerance", force_tolerance},
          {"steps_per_sample", steps_per_sample},
          {"steady_start_iterations", steady_start_iterations},
          {"outer_correctors", outer_correctors},
          {"correctors", correctors},
          {"pimple_relaxation_U", pimple_relaxation_U},
          {"pimple_relaxation_p", pimple_relaxation_p},
          {"pimple_relaxation_turbulence", pimple_relaxation_turbulence},
          {"simple_consistent", simple_consistent},
          {"simple_relaxation_U", simple_relaxation_U},
          {"simple_relaxation_p", simple_relaxation_p},
          {"simple_relaxation_turbulence", simple_relaxation_turbulence},
          {"nonorthogonal_correctors", nonorthogonal_correctors},
          {"turbulence_intensity", turbulence_intensity},
          {"viscosity_ratio", viscosity_ratio},
          {"kinematic_viscosity_m2ps", kinematic_viscosity},
          {"turbulence_model", turbulence_model},
          {"grad_scheme", grad_scheme}};
}

FoamNumerics read_foam_numerics(const std::string& file) {
  const nlohmann::json j = load_json_file(file);
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  FoamNumerics n;
  const std::string tag = r.string("freerun");
  r.require(tag == "openfoam_settings", "freerun", "the file type \"openfoam_settings\"", "\"" + tag + "\"");
  auto integer = [&](const char* key, int& v, int min) {
    if (const auto x = r.optional_integer(key)) {
      v = *x;
      r.require(v >= min, key, "an integer >= " + std::to_string(min), std::to_string(v));
    }
  };
  auto positive = [&](const char* key, double& v) {
    if (const auto x = r.optional_number(key)) {
      v = *x;
      r.require(v > 0, key, "a positive number", format_number(v));
    }
  };
  integer("steady_iterations", n.steady_iterations, 1);
  positive("residual_p", n.residual_p);
  positive("residual_U", n.residual_U);
  positive("residual_turbulence", n.residual_turbulence);
  integer("force_window", n.force_window, 1);
  positive("force_tolerance", n.force_tolerance);
  integer("steps_per_sample", n.steps_per_sample, 1);
  integer("steady_start_iterations", n.steady_start_iterations, 0);
  integer("outer_correctors", n.outer_correctors, 1);
  integer("correctors", n.correctors, 1);
  auto fraction = [&](const char* key, double& v) {
    if (const auto x = r.optional_number(key)) {
      v = *x;
      r.require(v > 0 && v <= 1, key, "a relaxation factor in (0, 1]", format_number(v));
    }
  };
  fraction("pimple_relaxation_U", n.pimple_relaxation_U);
  fraction("pimple_relaxation_p", n.pimple_relaxation_p);
  fraction("pimple_relaxation_turbulence", n.pimple_relaxation_turbulence);
  if (const auto b = r.optional_boolean("simple_consistent")) n.simple_consistent = *b;
  fraction("simple_relaxation_U", n.simple_relaxation_U);
  fraction("simple_relaxation_p", n.simple_relaxation_p);
  fraction("simple_relaxation_turbulence", n.simple_relaxation_turbulence);
  // SIMPLE without the consistent correction and without pressure relaxation diverges
  r.require(n.simple_consistent || n.simple_relaxation_p < 1, "simple_relaxation_p",
            "a pressure relaxation below 1 with \"simple_consistent\": false", format_number(n.simple_relaxation_p));
  integer("nonorthogonal_correctors", n.nonorthogonal_correctors, 0);
  positive("turbulence_intensity", n.turbulence_intensity);
  positive("viscosity_ratio", n.viscosity_ratio);
  positive("kinematic_viscosity_m2ps", n.kinematic_viscosity);
  if (r.has("turbulence_model")) n.turbulence_model = r.choice("turbulence_model", {"kOmegaSST", "laminar"});
  if (r.has("grad_scheme"))
    n.grad_scheme = r.choice("grad_scheme", {"Gauss linear", "leastSquares", "cellLimited Gauss linear 1",
                                             "cellLimited leastSquares 1"});
  r.optional_string("note");
  r.finish();
  d.throw_if_any();
  return n;
}

double FoamCase::end_time() const {
  if (!transient()) return numerics.steady_iterations;
  return static_cast<double>(run.sample_count() - 1) * run.sample_interval;
}

Vec3 FoamCase::inflow_mesh() const {
  if (transient()) return Vec3(run.speed, 0, 0);
  const auto m = identification::prescribed_motion(run, 0.0);
  return R_BM().transpose() * (-m.nu.head<3>());
}

Vec3 FoamCase::arm_rotation_mesh() const {
  // R_BM is a proper rotation (det +1), so the angular velocity maps like a vector
  return R_BM() * identification::prescribed_motion(run, 0.0).nu.tail<3>();
}

Vec3 FoamCase::arm_centre_mesh() const {
  const auto m = identification::prescribed_motion(run, 0.0);
  const Vec3 W = m.nu.tail<3>(), V = m.nu.head<3>();
  return reference_point_mesh + R_BM() * (W.cross(V) / W.squaredNorm());
}

Mat3 R_BM() { return Vec3(-1, 1, -1).asDiagonal(); }

std::string unsupported_reason(const identification::CaptiveRun& run, bool appended_planes) {
  // (the programme loader has made sure exactly one of r' and q' is non-zero)
  if (run.type == TestType::rotating_arm &&
      ((run.r_prime != 0 && run.incidence != 0) || (run.q_prime != 0 && run.drift != 0)))
    return "a rotating arm's velocity must be normal to its axis (drift with r', incidence with q')";
  if (run.delta_b != 0) return "sail-plane deflections need sail planes; the appended SUBOFF surface has none";
  if ((run.delta_r != 0 || run.delta_s != 0) && !appended_planes)
    return "stern-plane deflections need the appended geometry: a snappy mesh spec (\"openfoam_snappy_mesh\", "
           "--mesh) with \"stern_planes\" in its appendages";
  if (run.eta != 1) return "eta != 1 needs a propeller; the OpenFOAM backend has none yet";
  return "";
}

bool needs_full_mesh(const identification::CaptiveRun& run) {
  return !(run.type == TestType::straight_tow && run.drift == 0 && run.incidence == 0);
}

std::string write_foam_case(const FoamCase& c, const std::string& polymesh_dir, const std::string& dir_in,
                            const nlohmann::json& provenance) {
  const fs::path dir(dir_in);
  fs::create_directories(dir);
  // the mesh
  const fs::path pm = dir / "constant" / "polyMesh";
  fs::remove_all(pm);
  fs::remove_all(dir / "initial");
  std::string all;
  if (c.snappy) {
    write_snappy_files(*c.snappy, c.level_shift, c.plane_deflection, dir.string(), all);
  } else {
    fs::create_directories(pm);
    for (const auto& e : fs::directory_iterator(polymesh_dir))
      if (e.is_regular_file()) fs::copy_file(e.path(), pm / e.path().filename(), fs::copy_options::overwrite_existing);
  }
  const std::vector<std::string> walls = c.walls();
  const FoamNumerics& n = c.numerics;
  const bool tr = c.transient();
  const Vec3 Uinf = c.inflow_mesh();
  const double U = Uinf.norm();
  const double k = 1.5 * std::pow(n.turbulence_intensity * U, 2);
  const double omega = k / (n.viscosity_ratio * n.kinematic_viscosity);
  const double nut = n.viscosity_ratio * n.kinematic_viscosity;

  // fields
  const std::string zg = "        type            zeroGradient;\n";
  auto fixed = [](const std::string& v) { return "        type            fixedValue;\n        value           uniform " + v + ";\n"; };
  auto inout = [](const std::string& v) {
    return "        type            inletOutlet;\n        inletValue      uniform " + v + ";\n        value           uniform " + v + ";\n";
  };
  auto calc = [](const std::string& v) { return "        type            calculated;\n        value           uniform " + v + ";\n"; };
  const bool arm = c.rotating();
  if (arm) {
    // the water at rest in the earth frame: relative velocity -Omega x (x - centre) where
    // it enters, zero gradient where it leaves; the hull at rest in the turning frame
    const std::string still = "        type            SRFFreestreamVelocity;\n        UInf            (0 0 0);\n"
                              "        relative        no;\n        value           uniform " + vec(Uinf) + ";\n";
    Field f{"Urel", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform " + vec(Uinf), still, still, still,
            "        type            noSlip;\n"};
    put(dir / "initial" / "Urel", field_file(f, c.wedge, walls), all);
    // the static pressure of water at rest is uniform: p = 0 on the outer boundary
    Field fp{"p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", zg, fixed("0"), fixed("0"), zg};
    put(dir / "initial" / "p", field_file(fp, c.wedge, walls), all);
  } else {
    Field f{"U", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform " + vec(Uinf), fixed(vec(Uinf)), inout(vec(Uinf)),
            "        type            freestreamVelocity;\n        freestreamValue uniform " + vec(Uinf) + ";\n        value           uniform " + vec(Uinf) + ";\n",
            tr ? "        type            movingWallVelocity;\n        value           uniform (0 0 0);\n"
               : "        type            noSlip;\n"};
    put(dir / "initial" / "U", field_file(f, c.wedge, walls), all);
    Field fp{"p", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform 0", zg, fixed("0"),
             "        type            freestreamPressure;\n        freestreamValue uniform 0;\n        value           uniform 0;\n", zg};
    put(dir / "initial" / "p", field_file(fp, c.wedge, walls), all);
  }
  {
    Field f{"k", "volScalarField", "[0 2 -2 0 0 0 0]", "uniform " + num(k), fixed(num(k)), inout(num(k)), inout(num(k)),
            "        type            kqRWallFunction;\n        value           uniform " + num(k) + ";\n"};
    put(dir / "initial" / "k", field_file(f, c.wedge, walls), all);
  }
  {
    Field f{"omega", "volScalarField", "[0 0 -1 0 0 0 0]", "uniform " + num(omega), fixed(num(omega)),
            inout(num(omega)), inout(num(omega)),
            "        type            omegaWallFunction;\n        value           uniform " + num(omega) + ";\n"};
    put(dir / "initial" / "omega", field_file(f, c.wedge, walls), all);
  }
  {
    Field f{"nut", "volScalarField", "[0 2 -1 0 0 0 0]", "uniform " + num(nut), calc(num(nut)), calc(num(nut)),
            calc(num(nut)), "        type            nutUSpaldingWallFunction;\n        value           uniform 0;\n"};
    put(dir / "initial" / "nut", field_file(f, c.wedge, walls), all);
  }
  // constant
  put(dir / "constant" / "transportProperties",
      header("dictionary", "transportProperties", "constant") + "transportModel  Newtonian;\n\nnu              " +
          num(n.kinematic_viscosity) + ";\n",
      all);
  put(dir / "constant" / "turbulenceProperties",
      header("dictionary", "turbulenceProperties", "constant") +
          (n.turbulence_model == "laminar"
               ? std::string("simulationType  laminar;\n")
               : std::string("simulationType  RAS;\n\nRAS\n{\n    RASModel        kOmegaSST;\n    turbulence      on;\n    printCoeffs     off;\n}\n")),
      all);
  if (arm) {
    const Vec3 W = c.arm_rotation_mesh();
    put(dir / "constant" / "SRFProperties",
        header("dictionary", "SRFProperties", "constant") + "SRFModel        rpm;\n\norigin          " +
            vec(c.arm_centre_mesh()) + ";\naxis            " + vec(W.normalized()) + ";\n\nrpmCoeffs\n{\n    rpm             " +
            num(W.norm() * 60.0 / (2.0 * M_PI)) + ";\n}\n",
        all);
  }
  if (tr) {
    const double t_end = c.end_time();
    const double T = c.run.period();
    const CaptivePath path(c.run, t_end + 0.1 * T);
    const int rows = static_cast<int>(std::ceil((t_end + 0.1 * T) / (T / 200))) + 1;
    const double dt = (t_end + 0.1 * T) / (rows - 1);
    std::string table = std::to_string(rows) + "\n(\n";
    for (int i = 0; i < rows; ++i) {
      const double t = i * dt;
      const CarriagePose p = path.pose(t);
      // mesh-axis displacement D X_C and rotation vector D (phi, theta, psi) (D = R_BM, a
      // rotation by pi about y): rotations are about single axes in the PMM tests
      const Vec3 d = R_BM() * p.X_C;
      const Vec3 rot = R_BM() * Vec3(p.Theta.phi, p.Theta.theta, p.Theta.psi) / deg;
      table += "(" + num(t) + " (" + vec(d) + " " + vec(rot) + "))\n";
    }
    table += ")\n";
    put(dir / "constant" / "motion.dat", table, all);
    put(dir / "constant" / "dynamicMeshDict",
        header("dictionary", "dynamicMeshDict", "constant") +
            "dynamicFvMesh   dynamicMotionSolverFvMesh;\n\nmotionSolverLibs (\"libfvMotionSolvers.so\");\n\n"
            "solver          solidBody;\n\nsolidBodyCoeffs\n{\n    solidBodyMotionFunction tabulated6DoFMotion;\n"
            "    tabulated6DoFMotionCoeffs\n    {\n        CofG            " + vec(c.reference_point_mesh) +
            ";\n        timeDataFileName \"<constant>/motion.dat\";\n    }\n}\n",
        all);
  }
  // system
  {
    std::string s = header("dictionary", "controlDict", "system");
    s += "application     " + c.solver() + ";\n\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n";
    s += "endTime         " + num(c.end_time()) + ";\ndeltaT          " + num(c.delta_t()) + ";\n";
    if (tr) s += "writeControl    runTime;\nwriteInterval   " + num(c.end_time()) + ";\n";
    else s += "writeControl    timeStep;\nwriteInterval   " + std::to_string(n.steady_iterations) + ";\n";
    s += "purgeWrite      1;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\n"
         "timeFormat      general;\ntimePrecision   10;\nrunTimeModifiable false;\n";
    if (tr) s += "adjustTimeStep  no;\n";
    auto forces = [&](const std::string& name, const std::string& patches) {
      return "    " + name + "\n    {\n        type            forces;\n        libs            (\"libforces.so\");\n"
             "        writeControl    timeStep;\n        writeInterval   1;\n        log             false;\n"
             "        patches         (" + patches + ");\n        rho             rhoInf;\n        rhoInf          " +
             num(c.density) + ";\n        CofR            " + vec(c.reference_point_mesh) + ";\n    }\n";
    };
    std::string all_walls;
    for (const auto& w : walls) all_walls += (all_walls.empty() ? "" : " ") + w;
    s += "\nfunctions\n{\n" + forces("forces", all_walls);
    if (walls.size() > 1)
      for (const auto& w : walls) s += forces("forces_" + w, w);
    s += "}\n";
    put(dir / "system" / "controlDict", s, all);
  }
  {
    std::string s = header("dictionary", "fvSchemes", "system");
    s += std::string("ddtSchemes\n{\n    default         ") + (tr ? "backward" : "steadyState") + ";\n}\n\n";
    s += "gradSchemes\n{\n    default         " + n.grad_scheme + ";\n}\n\n";
    const std::string b = tr ? "" : "bounded ";
    const std::string Uf = c.velocity_field();
    s += "divSchemes\n{\n    default         none;\n    div(phi," + Uf + ")   " + b + "Gauss linearUpwind grad(" + Uf + ");\n"
         "    div(phi,k)      " + b + "Gauss upwind;\n    div(phi,omega)  " + b + "Gauss upwind;\n"
         "    div((nuEff*dev2(T(grad(" + Uf + "))))) Gauss linear;\n}\n\n";
    s += "laplacianSchemes\n{\n    default         Gauss linear limited corrected 0.5;\n}\n\n"
         "interpolationSchemes\n{\n    default         linear;\n}\n\n"
         "snGradSchemes\n{\n    default         limited corrected 0.5;\n}\n\n"
         "wallDist\n{\n    method          meshWave;\n}\n";
    put(dir / "system" / "fvSchemes", s, all);
  }
  {
    std::string s = header("dictionary", "fvSolution", "system");
    s += "solvers\n{\n";
    s += solver_dict("p", "GAMG", 1e-8, tr ? 0.01 : 0.05);
    if (tr) {
      s += solver_dict("pFinal", "GAMG", 1e-8, 0);
      s += solver_dict("pcorr", "GAMG", 1e-6, 0);
      s += solver_dict("pcorrFinal", "GAMG", 1e-6, 0);
    }
    s += solver_dict("\"(" + c.velocity_field() + "|k|omega)\"", "smoothSolver", 1e-10, 0.1);
    if (tr) s += solver_dict("\"(U|k|omega)Final\"", "smoothSolver", 1e-10, 0);
    s += "}\n\n";
    if (tr) {
      s += "PIMPLE\n{\n    momentumPredictor yes;\n    nOuterCorrectors " + std::to_string(n.outer_correctors) +
           ";\n    nCorrectors     " + std::to_string(n.correctors) + ";\n    nNonOrthogonalCorrectors " +
           std::to_string(n.nonorthogonal_correctors) + ";\n    correctPhi      no;\n}\n\n";
      if (n.pimple_relaxation_U == 1 && n.pimple_relaxation_p == 1 && n.pimple_relaxation_turbulence == 1)
        s += "relaxationFactors\n{\n    equations\n    {\n        \".*\"            1;\n    }\n}\n";
      else  // the last outer corrector (the *Final solves) unrelaxed
        s += "relaxationFactors\n{\n    fields\n    {\n        p               " + num(n.pimple_relaxation_p) +
             ";\n        pFinal          1;\n    }\n    equations\n    {\n        U               " +
             num(n.pimple_relaxation_U) + ";\n        \"(k|omega)\"     " + num(n.pimple_relaxation_turbulence) +
             ";\n        \"(U|k|omega)Final\" 1;\n    }\n}\n";
    } else {
      s += "SIMPLE\n{\n    nNonOrthogonalCorrectors " + std::to_string(n.nonorthogonal_correctors) +
           ";\n    consistent      " + (n.simple_consistent ? "yes" : "no") +
           ";\n    residualControl\n    {\n        p               " + num(n.residual_p) +
           ";\n        " + c.velocity_field() + "    " + num(n.residual_U) + ";\n        \"(k|omega)\"     " +
           num(n.residual_turbulence) + ";\n    }\n}\n\nrelaxationFactors\n{\n";
      if (n.simple_relaxation_p < 1)
        s += "    fields\n    {\n        p               " + num(n.simple_relaxation_p) + ";\n    }\n";
      s += "    equations\n    {\n        " + c.velocity_field() + "    " + num(n.simple_relaxation_U) +
           ";\n        \"(k|omega)\"     " + num(n.simple_relaxation_turbulence) + ";\n    }\n}\n";
    }
    put(dir / "system" / "fvSolution", s, all);
  }
  put(dir / "system" / "decomposeParDict",
      header("dictionary", "decomposeParDict", "system") + "numberOfSubdomains " + std::to_string(c.np) +
          ";\n\nmethod          hierarchical;\n\nhierarchicalCoeffs\n{\n    n               (" +
          std::to_string(c.np) + " 1 1);\n    delta           0.001;\n    order           xyz;\n}\n",
      all);

  // A PMM run's steady precursor: the same case as a straight tow at the run's speed (the
  // carriage frame of the PMM case, the hull at rest in it), solved by simpleFoam in
  // precursor/ and mapped onto the start of the PMM run by mapFields -consistent.
  const bool precursor = tr && n.steady_start_iterations > 0;
  if (precursor) {
    FoamCase pre = c;
    pre.run.type = TestType::straight_tow;
    pre.run.drift = pre.run.incidence = 0;
    pre.run.amplitude = pre.run.frequency = 0;
    pre.numerics.steady_iterations = n.steady_start_iterations;
    pre.numerics.steady_start_iterations = 0;
    all += "precursor " + write_foam_case(pre, polymesh_dir, (dir / "precursor").string(), provenance) + "\n";
  } else {
    fs::remove_all(dir / "precursor");
  }

  // the id covers every file of the case but run.sh and case.json themselves
  if (!c.snappy)
    for (const auto& f : {"points", "faces", "owner", "neighbour", "boundary"}) all += file_hash((pm / f).string());
  const std::string id = content_hash(all);

  const std::string solver = c.solver();
  std::string sh = "#!/usr/bin/env bash\n";
  sh += "# Captive run '" + c.run.name + "' (" + std::string(identification::test_type_name(c.run.type)) +
        ") as an OpenFOAM v1912 case, written by freerun " + version() + ".\n";
  sh += "# Run with: bash run.sh (from anywhere). Cleans the outputs of an earlier run first.\n";
  sh += "# Batch systems: MPIRUN may name the launcher (default mpirun).\n";
  sh += "set -u\ncd \"$(dirname \"${BASH_SOURCE[0]}\")\"\n";
  sh += "export WM_PROJECT_DIR=\"${WM_PROJECT_DIR:-/usr/share/openfoam}\"\n";
  sh += "if [ \"$(id -u)\" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi\n";
  sh += "case_id=" + id + "\n";
  sh += "rm -rf postProcessing processor* 0 log.* freerun-status freerun-started\n";
  sh += "for d in [0-9]*; do case \"$d\" in *[!0-9.e+-]*) ;; *) rm -rf \"$d\" ;; esac; done\n";
  sh += "touch freerun-started\nstatus=0\n";
  sh += "step() { local name=$1; shift; \"$@\" > \"log.$name\" 2>&1 || { status=$?; echo \"$name failed (exit $status), "
        "see $PWD/log.$name\"; }; }\n";
  if (c.snappy) {
    sh += "rm -rf constant/polyMesh\n";
    sh += snappy_run_steps(*c.snappy);
  }
  sh += "cp -r initial 0\n";
  if (precursor) {
    sh += "[ $status = 0 ] && step precursor bash precursor/run.sh\n";
    if (c.np > 1) sh += "[ $status = 0 ] && step reconstructPar reconstructPar -case precursor -latestTime\n";
    sh += "[ $status = 0 ] && step mapFields mapFields precursor -consistent -sourceTime latestTime\n";
  }
  if (c.np > 1) {
    sh += "[ $status = 0 ] && step decomposePar decomposePar -force\n";
    sh += "[ $status = 0 ] && step " + solver + " ${MPIRUN:-mpirun} -np " + std::to_string(c.np) + " " + solver +
          " -parallel\n";
  } else {
    sh += "[ $status = 0 ] && step " + solver + " " + solver + "\n";
  }
  sh += "echo \"case_id=$case_id exit=$status\" > freerun-status\nexit $status\n";
  write_text_atomic((dir / "run.sh").string(), sh);
  fs::permissions(dir / "run.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);

  nlohmann::json j;
  j["freerun"] = "openfoam_case";
  j["case_id"] = id;
  j["freerun_version"] = version();
  j["openfoam"] = "v1912";
  j["test"] = identification::test_entry(c.run);
  j["run"] = c.run.name;
  j["solver"] = solver;
  j["np"] = c.np;
  j["mesh"] = {{"label", c.mesh_label}, {"cells", c.cells}, {"wedge", c.wedge},
               {"wedge_angle_deg", c.wedge ? to_deg(c.wedge_angle) : 0.0}};
  j["walls"] = walls;
  if (c.snappy) {
    j["mesh"]["generator"] = "snappyHexMesh (cells counted by checkMesh at collection)";
    j["mesh"]["snappy_spec"] = fs::absolute(c.snappy->file).lexically_normal().string();
    j["mesh"]["level_shift"] = c.level_shift;
    j["mesh"]["stern_position"] = c.snappy->stern_planes ? c.snappy->stern_position : "";
    j["mesh"]["min_patch_faces"] = c.snappy->min_patch_faces;
    nlohmann::json d = nlohmann::json::object();
    if (c.snappy->stern_planes)
      for (int i = 0; i < 4; ++i) d[suboff_plane_names()[i]] = to_deg(c.plane_deflection[i]);
    j["plane_deflection_deg"] = d;
    j["plane_stock_x_m"] = c.snappy->stern_planes ? default_stock_x_ft(c.snappy->stern_te_ft()) * 0.3048 : 0.0;
    j["plane_stock_note"] = "radial stock at the quarter chord of the mid-exposed-span chord: a freerun assumption, "
                            "no stock position is published (cfd/mesh/appended_surface.hpp)";
  }
  j["density_kgpm3"] = c.density;
  j["reference_point_mesh_m"] = {c.reference_point_mesh.x(), c.reference_point_mesh.y(), c.reference_point_mesh.z()};
  j["inflow_mesh_mps"] = {Uinf.x(), Uinf.y(), Uinf.z()};
  j["end_time"] = c.end_time();
  if (precursor) j["precursor"] = {{"dir", "precursor"}, {"solver", "simpleFoam"}, {"iterations", n.steady_start_iterations},
                                   {"mapping", "mapFields -consistent -sourceTime latestTime"}};
  j["delta_t"] = c.delta_t();
  j["numerics"] = n.to_json();
  j["provenance"] = provenance;
  write_json_atomic((dir / "case.json").string(), j);
  return id;
}

}  // namespace freerun::cfd::openfoam
