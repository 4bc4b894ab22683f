#pragma once
// A propeller in open water on a one-blade passage (issue 25, item 3): the passage mesh
// from gmsh (mesh/passage_mesh.hpp), then per advance ratio a steady `cfd run` in the
// frame turning with the propeller, and K_T, K_Q and eta_0 of the whole wheel.
//
// Per J the case is the CFD template (a cfd_case file: fluid, turbulence, schemes,
// solvers, SIMPLE controls, output intervals) with what the open-water point fixes put in:
// the mesh (gmsh, the passage), the inflow V_A = J n D along +x (absolute velocity), the
// rotating frame (the propeller's sense of rotation about x, n revolutions per second),
// the cyclic sides (sectors = Z), the boundaries (inlet velocity_inlet, outlet
// pressure_outlet, outer slip, blade and hub no_slip_wall turning with the frame, the
// sides cyclic), the force patches (blade, hub; moments about the origin) and the run's
// folder. n follows from the case's Reynolds number at 0.7 R,
// Re = c_0.7 sqrt(V_A^2 + (0.7 pi n D)^2) / nu, with the template's nu.
#include <string>
#include <vector>

#include "cfd/mesh/passage_mesh.hpp"
#include "nlohmann/json.hpp"

namespace freerun::cfd {

struct OpenWaterRequest {
  std::string propeller_file;
  std::string cfd_template;
  std::vector<double> J;  ///< empty: the case's series
  PassageMeshSpec mesh;
  int max_iterations = -1;  ///< < 0: the template's
  std::string gmsh = "gmsh";
};

struct OpenWaterRow {
  double J = 0, n_rps = 0, V_A = 0, KT = 0, KQ = 0, eta0 = 0;
  double thrust_N = 0, torque_Nm = 0;  ///< whole wheel
  double blade_thrust_N = 0, blade_torque_Nm = 0, hub_thrust_N = 0, hub_torque_Nm = 0;
  double viscous_thrust_N = 0, viscous_torque_Nm = 0;
  int iterations = 0;
  std::string status;
  double cpu_s = 0;
};

struct OpenWaterResult {
  nlohmann::json configuration;  ///< the resolved propeller, template, mesh spec, per-J cases
  int cells = 0;
  double mesh_cpu_s = 0;
  std::vector<OpenWaterRow> rows;
};

/// The template is checked before the mesher runs. Bad input: InputError naming the file
/// and key; a J outside the case's range: InputError naming the --J entry. A mesher
/// failure: std::runtime_error naming the step and its log in `work_dir`.
OpenWaterResult run_open_water(const OpenWaterRequest& r, const std::string& work_dir, bool quiet);

/// The passage mesh alone (work_dir/passage.geo, passage.msh, gmsh.log); returns the .msh.
std::string mesh_passage(const PropellerDefinition& p, const PassageMeshSpec& s, const std::string& work_dir,
                         const std::string& gmsh = "gmsh");

}  // namespace freerun::cfd
