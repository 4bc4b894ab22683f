#pragma once
// A vehicle definition (physics.md section 6): mass properties, hydrostatics, reference
// length and water density, hull geometry reference, control-plane layout with limits,
// propeller and autopilot gains. Loaded from a JSON file with unit-suffixed keys; all
// values are SI once loaded. Body axes: origin at the reference point given in the
// file (the seed uses the CG), x forward, y starboard, z down.
//
// Inertia: the file gives the tensor about the CG or about the origin
// (`inertia_about`), with products of inertia defined as Ixy = integral(x y dm), so that
// I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]] (Fossen 1994 eq. 2.94).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "freerun/autopilot.hpp"
#include "freerun/control_planes.hpp"
#include "freerun/hydrostatics.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/propulsion.hpp"
#include "freerun/rigid_body.hpp"

namespace freerun {

struct HullReference {
  std::string form;              ///< "suboff", "spheroid", "bb2-parametric", "offsets", ...
  double length = 0.0;           ///< m
  double diameter = 0.0;         ///< m
  nlohmann::json definition;     ///< the whole hull object, for the mesher
};

/// A fixed (undeflected) vertical lifting surface on top of the hull: the sail (fairwater)
/// of a submarine, a section of chord c and height h standing on the deck. Geometry only:
/// the fast model does not use it (its effect is in the coefficients); the CFD free run and
/// captive runs carry it as an actuator surface (cfd/models/actuator_surface.hpp) with deflection 0.
struct Sail {
  Vec3 leading_edge_root = Vec3::Zero();  ///< leading edge at the root (deck), body axes, m
  double height = 0.0;           ///< root to tip, upwards (-z body), m
  double chord = 0.0;            ///< m
  double thickness_ratio = 0.0;  ///< t/c of the section (the actuator surface has no thickness)
};

struct Vehicle {
  std::string name;
  std::string file;              ///< where it was loaded from
  double reference_length = 0.0; ///< L, m
  double density = 0.0;          ///< rho, kg/m^3
  double gravity = 9.81;         ///< m/s^2
  MassProperties mass;           ///< I_O about the origin
  Mat3 inertia_cg = Mat3::Zero();
  Vec3 r_B = Vec3::Zero();       ///< centre of buoyancy, body axes, m
  double volume = 0.0;           ///< displaced volume, m^3
  double nose_x = 0.0;           ///< body-axis x of the nose, m
  HullReference hull;
  ControlPlanes planes;
  std::optional<Propeller> propeller;
  std::optional<Sail> sail;      ///< fixed sail, for the CFD (absent: not modelled there)
  AutopilotGains autopilot;
  std::string coefficients_file; ///< default coefficient file, resolved path ("" if none)
  nlohmann::json resolved;       ///< resolved configuration in SI, for result sidecars

  double weight() const { return mass.mass * gravity; }
  double buoyancy() const { return density * gravity * volume; }
  Hydrostatics hydrostatics() const { return {weight(), buoyancy(), mass.r_G, r_B}; }
  /// Index of a plane by name, or -1.
  int plane_index(const std::string& name) const;
};

/// Load and validate; throws InputError listing every problem of the file.
Vehicle load_vehicle(const std::string& path);
/// Parse into `diag` without throwing (for `freerun check`).
Vehicle parse_vehicle(const nlohmann::json& j, const std::string& file, Diagnostics& diag);

/// Propeller curves from a JSON object ({"kind": "wageningen-b", ...} or "table").
std::shared_ptr<const PropellerCurves> parse_propeller_curves(JsonObjectReader& r);

/// Resolve `relative` against the directory of `file`.
std::string resolve_relative(const std::string& file, const std::string& relative);

}  // namespace freerun
