#pragma once
// Propeller blades and hub from a radial table, as closed named surfaces (ASCII STL through
// appended_surface.hpp's writer) for snappyHexMesh or gmsh.
//
// The definition (a "propeller" case file, cases/propellers/README.md): Z blades, D, the hub,
// and per radius r/R the chord c/D, the pitch P/D, the skew angle, the rake/D, the section
// form with its t/c and f/c (naca66-dtrc-a0.8) or t/c and b/c (wageningen-b); see
// propeller_sections.hpp for the forms.
//
// Conventions (the ITTC/OpenProp ones; dtmb4119.md, wageningen_b.md):
//   axes      x along the shaft, pointing aft (downstream in open water: the inflow runs
//             along +x and the thrust on the propeller along -x); y starboard, z up; the
//             propeller plane x = 0 holds the generator line of blade 1, which points
//             along +z; blade k's generator lies 360 (k - 1)/Z deg further in the sense of
//             rotation. Metres.
//   rotation  right-handed: clockwise seen from astern (from +x looking forward), so blade
//             1 turns from +z toward +y and the angular velocity points along -x.
//   section   the section at radius r lies on the cylinder of that radius: its nose-tail
//             line on the helix of pitch P(r), of pitch angle phi = atan(P/(2 pi r)), the
//             leading edge leading in the sense of rotation; the face (pressure side)
//             faces aft, the back faces forward. Section coordinates (xi, y) are laid out
//             in the developed cylinder (circumferential arc s = r theta, axial x) about the
//             mid-chord point and wrapped onto it.
//   skew      the angle theta_s of the mid-chord point from the generator line, seen along
//             the axis, positive toward the trailing edge (against the rotation: skew-back).
//             The section slides along its own pitch helix, so the mid-chord lies at
//             theta = -theta_s, x = rake + r theta_s tan(phi) (the skew-induced rake).
//   rake      the axial position of the generator line, positive aft.
//
// Radial distributions: each column is interpolated by monotone cubic Hermite polynomials
// in sqrt(1 - r/R), which follows the square-root closure of the chord at a round tip; the
// first row is held constant below its radius. The blade runs from inside the hub (0.8 of
// the hub radius, or of the first row's radius if that is smaller) to the tip, closed at the
// root by a flat cap inside the hub and at the tip by a fan to the tip point (zero tip
// chord) or a cap (finite tip chord). The hub is a cylinder of the hub diameter with
// ellipsoidal end caps; blade roots overlap it, so the union of the solids is watertight.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/mesh/propeller_sections.hpp"
#include "freerun/input_error.hpp"

namespace freerun::cfd {

enum class Handedness { right, left };

/// One row of the blade table.
struct BladeStation {
  double r_over_R = 0;
  double chord_over_D = 0;
  double pitch_over_D = 0;
  double skew = 0;          ///< rad, at the mid-chord, positive toward the trailing edge
  double rake_over_D = 0;   ///< generator line, positive aft
  SectionShape section;     ///< t/c, f/c or b/c
};

struct HubSpec {
  double diameter_ratio = 0;            ///< d_h/D
  double upstream_length_over_D = 0;    ///< forward end at x = -this D
  double downstream_length_over_D = 0;  ///< aft end at x = +this D
  double cap_length_over_D = 0;         ///< axial semi-axis of each ellipsoidal end cap
};

/// The open-water series of a propeller case (`open_water`): the advance ratios to run
/// and the range of J the case allows (where its measured or reference curve holds), and
/// the chord Reynolds number at 0.7 R of the test, Re = c_0.7 sqrt(V_A^2 + (0.7 pi n D)^2)
/// / nu. Every J of the series lies within [J_min, J_max].
struct OpenWaterSeries {
  std::vector<double> J;
  double J_min = 0, J_max = 0;
  double reynolds_07R = 0;
};

struct PropellerDefinition {
  std::string file;
  std::string name;
  int blades = 0;
  double diameter = 0;  ///< D, m
  Handedness rotation = Handedness::right;
  HubSpec hub;
  std::vector<BladeStation> stations;
  std::optional<OpenWaterSeries> open_water;

  double radius() const { return 0.5 * diameter; }
  double hub_radius() const { return 0.5 * hub.diameter_ratio * diameter; }
  SectionForm section_form() const { return stations.front().section.form; }
};

/// Read a "propeller" case file strictly; InputError names the file, the row's JSON path
/// (/blade/N/key) and the value for radii out of order, a chord or pitch that is not
/// positive inside the blade, an unknown section form, an advance ratio of the open-water
/// series outside the case's range (/open_water/J, its entry and value), and every other
/// bad key.
PropellerDefinition read_propeller_definition(const std::string& file);
PropellerDefinition parse_propeller_definition(const nlohmann::json& j, const std::string& file,
                                               Diagnostics& diag);
/// The definition as JSON (the resolved configuration written beside the surfaces).
nlohmann::json to_json(const PropellerDefinition& p);

/// The radial distributions at r/R (see the header comment).
class BladeDistribution {
 public:
  explicit BladeDistribution(const PropellerDefinition& p);
  BladeStation at(double r_over_R) const;

 private:
  SectionForm form_;
  std::vector<double> s_;  ///< sqrt(1 - r/R), increasing
  std::vector<std::vector<double>> y_, d_;
  double r_first_;
};

struct PropellerResolution {
  int chordwise = 40;  ///< points per section side, leading to trailing edge
  int spanwise = 30;   ///< sections from the first row to the tip (the table's radii are added)
};

/// "blade_1" ... "blade_Z", then "hub". Throws InputError (naming the hub keys) when the
/// blade root does not lie inside the hub's cylinder.
std::vector<SurfaceSolid> make_propeller_surface(const PropellerDefinition& p,
                                                 const PropellerResolution& res);

/// The section rings of blade `k` (0 for blade_1) that make_propeller_surface joins, from
/// the root ring inside the hub to the last ring with a chord (a zero tip chord's point is
/// left out): each ring from the leading edge along the back to the trailing edge and back
/// along the face, not repeating its first point. For a CAD kernel's lofted blade (gmsh).
std::vector<std::vector<Vec3>> blade_rings(const PropellerDefinition& p, const PropellerResolution& res, int k);

/// A section measured back from a blade's triangulated surface: the curve where the
/// cylinder of radius r cuts it, unwrapped to the developed plane (s = r theta, x).
/// Leading edge: the point farthest forward along the nose-tail line; trailing edge: the
/// middle of the blunt trailing-edge face, or the sharp trailing-edge point. Thickness and
/// camber normal to the nose-tail line: the largest (upper - lower), the largest
/// (upper + lower)/2 over the chord. SI: metres, radians.
struct MeasuredSection {
  double chord = 0;
  double pitch_angle = 0;         ///< phi of the nose-tail line
  double pitch = 0;               ///< 2 pi r tan(phi)
  double thickness = 0;           ///< t
  double camber = 0;              ///< f
  double thickness_position = 0;  ///< b/c
  double skew = 0;                ///< rad
  double rake = 0;                ///< m
  double angular_extent = 0;      ///< rad, the section seen along the axis
  double area = 0;                ///< m^2, of the cut in the developed plane
  int points = 0;                 ///< points of the cut
};
/// blade_index 0 for blade_1. nullopt when the cylinder does not cut the blade in one loop.
std::optional<MeasuredSection> measure_blade_section(const SurfaceSolid& blade, int blade_index,
                                                     const PropellerDefinition& p, double r);

/// Every table row with a chord, measured back from blade_1 (solids[0]) against the table:
/// the errors in per cent of D of the chord, of the pitch angle as the displacement of the
/// chord's ends (c dphi), of the pitch, of the thickness, of the camber (naca66-dtrc-a0.8:
/// f/c; wageningen-b: the flat face's t/2) and of the mid-chord's skew (r dtheta_s) and rake.
struct SectionCheckRow {
  double r_over_R = 0;
  BladeStation table;
  MeasuredSection measured;
  double chord_error = 0, pitch_angle_error = 0, pitch_error = 0, thickness_error = 0,
         camber_error = 0, skew_error = 0, rake_error = 0;  ///< per cent of D
  double max_error() const;  ///< of chord, pitch angle, thickness and camber
};
/// Throws std::runtime_error when a station cannot be cut.
std::vector<SectionCheckRow> check_sections(const PropellerDefinition& p,
                                            const std::vector<SurfaceSolid>& solids);

/// A_E/A_0 = Z (integral of c dr)/(pi R^2) and A_P/A_0 = Z (integral of r dtheta dr)/(pi R^2)
/// over the blade from the hub radius to the tip (the projected area is that of the blade
/// outline seen along the axis).
struct AreaRatios {
  double expanded = 0;
  double projected = 0;
};
/// From the surface of blade_1, by quadrature in sqrt(1 - r/R) with `intervals` intervals.
AreaRatios area_ratios_from_surface(const SurfaceSolid& blade, const PropellerDefinition& p,
                                    int intervals = 200);
/// From the table (its interpolated c/D; the projected chord c cos(phi), thickness ignored).
AreaRatios area_ratios_from_table(const PropellerDefinition& p, int intervals = 200);

}  // namespace freerun::cfd
