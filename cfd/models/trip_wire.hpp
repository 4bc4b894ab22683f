#pragma once
// A boundary-layer trip wire as a momentum sink: a wire of diameter d lying on a wall
// patch along the line where the patch crosses a plane (point x_w, normal e, the flow
// direction), as on towing-tank models (SUBOFF: 0.025 in at 8.5 in from the nose,
// ../shared/data/reference.md section 1.1). The wire is far thinner than a cell along the
// wall, so it is not meshed. Its drag is that of a bluff body in the boundary layer's
// approach velocity: per unit frontal area rho C_d |u_a|^2 / 2, along the local flow, with
// u_a the velocity of the cell upstream of each wire cell (the neighbour across its most
// upstream face), over the frontal area that the cells crossed by the plane within a wall
// distance d hold. A bluff body's C_d refers to the approach stream. A sink on the cell's
// own velocity acts like a screen, which the flow partly bypasses, and so gives less than
// C_d times the approach dynamic pressure (results/suboff-resistance/trip-wire-local-velocity.md
// and docs/validation/suboff-resistance.md have both on SUBOFF).
//
// A cell belongs to the wire if the wall-normal range of its points, measured from the
// nearest wall face that the plane cuts, overlaps [0, d], and its extent along that wall
// (in the stream's direction t) holds the wire's foot, where the plane meets the face
// (half-open, so that a foot on a mesh line takes one column of cells; on a sloping wall
// the plane itself leans across two columns). Its frontal area is A_c = V_c f_c / L_c: L_c the cell's extent along the wall in
// the stream's direction (e with its wall-normal part removed), f_c the fraction of its
// wall-normal extent below d. For a column of stacked cells sum A_c is d times the wire's
// length (a test checks). The sink is implicit, sp_c = -C_d A_c |u_a|^2 / (2 V_c |u_c|), so
// the force on the fluid is sum rho sp_c u_c V_c, and the wire, part of the model, receives
// the opposite. C_d is the case's input: a circular cylinder at the wire Reynolds numbers
// of a tank model (10^3 to 10^4) has about 1 to 1.2 in a uniform stream, and less on a
// wall; no published value for a wire inside a boundary layer is built in.
//
// Fixed meshes only (freerun cfd run): the velocity relative to the wire is the cell
// velocity.
#include <string>
#include <vector>

#include "cfd/numerics/forces.hpp"
#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun::cfd {

struct TripWireGeometry {
  int patch = -1;                ///< wall patch the wire lies on
  Vec3 point = Vec3::Zero();     ///< a point of the wire's plane, mesh axes, m
  Vec3 normal = Vec3::UnitX();   ///< the plane's normal (the flow direction), unit
  double diameter = 0;           ///< d, m
  double drag_coefficient = 0;   ///< C_d on the approach velocity
};

class TripWire final : public MomentumSource {
 public:
  /// Throws InputError (naming `source`, the case file) when the diameter or C_d is not
  /// positive, no cell of the patch's boundary layer is cut by the plane, or a wire cell
  /// has no cell upstream.
  TripWire(const Mesh& mesh, const TripWireGeometry& g, const std::string& source);

  void add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su, std::vector<double>& sp) const override;

  /// Force and moment on the wire (the opposite of what it does to the fluid), in the
  /// reference's body axes and scale (a wedge's 2 pi / angle), N and N m.
  std::pair<Vec3, Vec3> force_on_wire(const Mesh& mesh, const FlowState& state, const ForceReference& ref) const;

  std::size_t cells() const { return cells_.size(); }
  /// sum A_c, m^2: the frontal area the mesh gives the wire (d times its length).
  double frontal_area() const;

 private:
  struct WireCell {
    int cell;
    int upstream;  ///< the cell whose velocity is the approach velocity
    double area;   ///< A_c, m^2
  };
  TripWireGeometry g_;
  std::vector<WireCell> cells_;
};

}  // namespace freerun::cfd
