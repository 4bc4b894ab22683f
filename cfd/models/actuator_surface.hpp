#pragma once
// Moving control planes as actuator surfaces (issue 5): each plane is a lifting surface
// whose force is computed strip by strip from the local inflow sampled from the flow and
// applied to the fluid, with the opposite sign, as a momentum source spread over the cells
// the plane occupies. The planes deflect without any mesh change.
//
// Geometry, in body axes: root point of the hinge line, span axis s (root to tip; the
// freerun plane convention: positive deflection rotates the plane about +s, thumb pointing
// away from the hull, moving the trailing edge along n = x_hat x s), span b, root and tip
// chords, hinge at a fraction of the chord from the leading edge.
//
// Section forces (per strip k of width ds and chord c_k), with w the inflow relative to
// the plane (the fluid velocity sampled one chord ahead of the strip's leading edge, so
// that the plane's own induced velocity is largely excluded, minus the plane's own
// velocity, the frame's at the strip's quarter chord), its
// component in the section plane w2, and alpha the angle between w2 and the deflected chord.
// Where the inflow is sampled (InflowSampling):
//  - ahead: the point one chord ahead along the body x axis, at the strip's own span
//    position. On a tapering hull (a tail cone) the hull is wider there than at the plane,
//    so the inner strips sample the wall cells or a point inside the hull and see almost no
//    inflow: BB2's stern planes, rooted 0.15 m off the axis where the cone is 0.165 m in
//    radius, sample two of four strips inside the hull (cfd/README.md, "Inflow sampling").
//  - wall_following: one chord ahead, then moved along the span axis until the point is as
//    far from the nearest wall as the strip's own centre (the normal distance to the
//    nearest wall face): the strip sees the boundary-layer velocity at its own height.
//  - slender_body: the strip's speed from the flow where the plane stands (the axial
//    relative velocity at the strip's mid-chord, the cells nearest it), its direction from
//    the undisturbed inflow (the far field relative to the plane: the body's own motion),
//    and the hull's interference from slender-body theory (Pitts, Nielsen & Kaattari 1957,
//    NACA Report 1307): the body's incidence at the plane enters multiplied by K_W(B), a
//    function of r/s (body radius at the plane over the tip's distance from the axis, the
//    radius found on the mesh's walls). The deflection enters with the factor 1 (the
//    plane as one half of the "wing alone" of the exposed panels joined, A_eff = 2 A,
//    which is what aspect_ratio_factor 2 is); the lift the plane induces on the hull
//    (K_B(W), k_B(W)) is not added, the meshed hull takes it from the plane's momentum
//    source. With `w` that direction scaled to the local axial speed, the section
//    forces below use alpha = K_W(B) alpha_body - delta.
//
// Planform: constant-taper planes (root and tip chord, one hinge fraction, one slab
// thickness), or a tabulated one ("planform": leading and trailing edge x and thickness
// at distances s from the root along the span): each strip then has the local chord, the
// leading edge where the sweep puts it (the hinge line stays through the root, so the
// hinge fraction varies along the span) and a slab of the local thickness, no more than a
// fifth of the local chord.
//
//   L = 1/2 rho |w2|^2 c_k ds C_L(alpha),  D = 1/2 rho |w2|^2 c_k ds C_D(alpha),
//   C_L = (1 - sigma) CLa alpha + sigma 2 sin(alpha) cos(alpha),
//   C_D = C_D0 + (1 - sigma) (CLa alpha)^2 / (pi e A_eff) + sigma 2 sin^2(alpha),
//   sigma = 1 / (1 + exp(-(|alpha| - alpha_stall) / alpha_width)),
//
// CLa from Helmbold's low-aspect-ratio lifting-surface formula, CLa = 2 pi A /(2 +
// sqrt(A^2 + 4)), with the effective aspect ratio A_eff (twice the geometric one for a
// plane mounted on the hull, the hull acting as a reflection plane): finite span and stall
// come from this section model, not from the grid, which on manoeuvring meshes cannot
// resolve the planes. Each strip's force is spread uniformly over the cells whose centres
// lie in its slab (thickness given, chord and strip width), normalised so that the
// applied volume integral equals the strip force exactly.
#include <functional>
#include <string>
#include <vector>

#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun {
class JsonObjectReader;
}

namespace freerun::cfd {

/// Where a strip samples its inflow (see above).
enum class InflowSampling { ahead, wall_following, slender_body };

/// Slender-body interference factors of a wing on a circular body (Pitts, Nielsen &
/// Kaattari 1957, NACA Report 1307, eqs. for K_W(B) and K_B(W); Nielsen, Missile
/// Aerodynamics, 1960, ch. 5), tau = r / s, body radius over the semispan of the wing with
/// the body, 0 <= tau < 1: K_W(B), the wing's lift in the presence of the body over the
/// lift of the wing alone (the exposed panels joined) at the same body incidence; K_B(W),
/// the lift it carries over onto the body; K_W(B) + K_B(W) = (1 + tau)^2.
double slender_body_kwb(double tau);
double slender_body_kbw(double tau);

/// A tabulated planform (body axes): at distances s from the root along the span axis, the
/// leading and trailing edges' body x (forward) and the section thickness.
struct Planform {
  std::vector<double> s, leading_edge_x, trailing_edge_x, thickness;
  bool empty() const { return s.empty(); }
  double chord(double at) const;
  double leading_edge(double at) const;
  double thickness_at(double at) const;
  /// Integral of the chord over the span, m^2.
  double area() const;
};

struct LiftingPlane {
  std::string name;
  Vec3 root = Vec3::Zero();      ///< hinge line at the root, body axes, m
  Vec3 span_axis = Vec3::UnitY();///< unit, root to tip
  double span = 0.0;             ///< m
  double root_chord = 0.0, tip_chord = 0.0;  ///< m
  double hinge_fraction = 0.25;  ///< hinge position from the leading edge, fraction of chord
  double thickness = 0.0;        ///< slab over which the force is spread, m
  double aspect_ratio_factor = 2.0;  ///< A_eff / A (2: hull as reflection plane)
  double cd0 = 0.0;              ///< zero-lift drag coefficient
  double oswald = 0.9;           ///< span efficiency e
  double alpha_stall = 0.0;      ///< rad
  double alpha_width = 0.0;      ///< rad, sharpness of the stall blend
  int strips = 8;
  InflowSampling sampling = InflowSampling::ahead;
  /// Tabulated planform (optional key "planform"); when given it holds the chords, the
  /// hinge fraction of every strip and the slab thickness (root_chord and tip_chord are
  /// its ends; hinge_fraction and thickness are not used).
  Planform planform;
  /// Where the plane's settings were read: the file and the JSON path of the object that
  /// holds "thickness_m", "strips" and "inflow_sampling" (empty when built in memory). The
  /// errors found only when the plane meets a mesh name them.
  std::string settings_file, settings_path;

  double area() const { return planform.empty() ? 0.5 * (root_chord + tip_chord) * span : planform.area(); }
  double aspect_ratio() const { return span * span / area(); }
  double effective_aspect_ratio() const { return aspect_ratio_factor * aspect_ratio(); }
  /// Helmbold's lift-curve slope for the effective aspect ratio, per radian.
  double lift_slope() const;
  bool IsValid(std::string* error) const;
};

/// The geometry and section keys of a plane in a settings file: "name", "root_m" (hinge
/// root, body axes), "spanwise_direction", "span_m", "root_chord_m", "tip_chord_m",
/// "hinge_fraction", "thickness_m", "aspect_ratio_factor", "cd0", "oswald",
/// "alpha_stall_deg", "alpha_width_deg", "strips", and the optional "inflow_sampling"
/// ("ahead", the default when absent so that older settings give the same numbers,
/// "wall_following" or "slender_body"). With the optional "planform" object ("s_m",
/// "leading_edge_x_m", "trailing_edge_x_m", "thickness_m": arrays of one length, s from 0
/// at the root to span_m, increasing) the keys root_chord_m, tip_chord_m, hinge_fraction
/// and thickness_m must be absent. The plane's settings_file and settings_path are the reader's. Errors
/// go to the reader's diagnostics;
/// the caller checks IsValid() and finishes the reader (other keys may follow).
LiftingPlane read_lifting_plane(JsonObjectReader& r);

/// The value of an "inflow_sampling" key; an unknown name is an error of the reader's key.
InflowSampling read_inflow_sampling(JsonObjectReader& r);
const char* to_string(InflowSampling s);

/// Section coefficients of a plane at angle of attack alpha.
struct SectionCoefficients {
  double cl = 0.0, cd = 0.0;
};
SectionCoefficients section_coefficients(const LiftingPlane& p, double alpha);

/// Rigid pose of the body in mesh coordinates: x_mesh = R x_body + origin.
struct BodyPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 origin = Vec3::Zero();
};

struct PlaneLoad {
  Vec3 force = Vec3::Zero();   ///< on the vehicle, body axes, N
  Vec3 moment = Vec3::Zero();  ///< on the vehicle about the body origin, body axes, N m
  double mean_alpha = 0.0;     ///< rad, span average
};

class ActuatorSurfaces final : public MomentumSource {
 public:
  ActuatorSurfaces(std::vector<LiftingPlane> planes, double density);
  /// Assign cells to strips and find the inflow sampling cells for the body pose.
  void locate(const Mesh& mesh, const BodyPose& pose);
  /// Deflections (rad), one per plane, freerun convention.
  void set_deflections(const std::vector<double>& delta);
  /// Re-assign cells to the deflected planes' slabs (done by update()).
  /// Compute the strip forces from the flow (absolute velocities U); frame_velocity(x) is
  /// the velocity of the body's frame at x in mesh coordinates (the body's own motion).
  void update(const Mesh& mesh, const std::vector<Vec3>& U, const std::function<Vec3(const Vec3&)>& frame_velocity = {});
  /// The far field's velocity in mesh axes (zero, the default, in the moving frame; the
  /// towed inflow in a body-fixed steady flow): slender_body takes the undisturbed inflow
  /// of a strip as this minus the frame velocity at the strip.
  void set_far_field_velocity(const Vec3& u) { far_field_ = u; }
  /// Same, with a prescribed inflow (for tests and isolated-plane checks), mesh axes.
  void update_uniform(const Vec3& relative_inflow_mesh);

  void add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su, std::vector<double>& sp) const override;
  const std::vector<PlaneLoad>& loads() const { return loads_; }
  const std::vector<LiftingPlane>& planes() const { return planes_; }
  /// Volume integral of the applied source (the force on the fluid), mesh axes, N.
  Vec3 integrated_fluid_force(const Mesh& mesh) const;

  /// Where each strip samples its inflow (set by locate()), for checks and reports.
  struct StripSample {
    int plane = -1;
    Vec3 centre_mesh = Vec3::Zero();  ///< the strip's centre on the undeflected hinge line
    Vec3 sample_mesh = Vec3::Zero();  ///< the sampling point
    double centre_wall_distance = 0;  ///< signed normal distance from the nearest wall face, m (< 0: inside)
    double sample_wall_distance = 0;  ///< the same for the sampling point
    double chord = 0, leading_edge_x = 0, thickness = 0;  ///< the strip's, body axes, m
    int cells = 0;                    ///< cell centres in the undeflected strip's slab
    double speed_ratio = 0;           ///< slender_body: local axial speed over the undisturbed one (last update)
  };
  /// slender_body: body radius at each plane (from the walls), r/s and K_W(B); 0 otherwise.
  struct PlaneInterference {
    double body_radius = 0, tau = 0, kwb = 0;
  };
  const std::vector<PlaneInterference>& interference() const { return interference_; }
  const std::vector<StripSample>& strip_samples() const { return samples_; }

 private:
  struct Strip {
    int plane;
    double chord, width;
    double hinge_fraction = 0.25, thickness = 0;  ///< the strip's (the plane's, or the planform's at mid-strip)
    Vec3 le_body;               ///< leading edge at mid-strip, body axes (undeflected hinge geometry)
    Vec3 mid_body;              ///< force point (quarter chord of the deflected section)
    int sample_cell = -1;
    std::vector<int> sample_cells;  ///< the cells nearest the sample point (ties averaged: a point on a mesh symmetry plane)
    double alpha = 0;               ///< rad, last update
    std::vector<int> candidates;  ///< cells of the box any deflection up to +-30 deg sweeps
    std::vector<int> cells;       ///< cells in the slab of the deflected plane
    double volume = 0.0;
    Vec3 force_mesh = Vec3::Zero();  ///< on the vehicle, mesh axes
  };
  void compute(std::size_t k, const Vec3& w_mesh);
  void compute_slender(std::size_t k, const Vec3& w_inf_mesh, double speed_ratio);
  void assign_cells(const Mesh& mesh);
  std::vector<LiftingPlane> planes_;
  double rho_;
  std::vector<double> delta_;
  std::vector<Strip> strips_;
  std::vector<PlaneLoad> loads_;
  std::vector<StripSample> samples_;
  std::vector<PlaneInterference> interference_;
  Vec3 far_field_ = Vec3::Zero();
  BodyPose pose_;
};

}  // namespace freerun::cfd
