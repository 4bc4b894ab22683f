#include "cfd/models/trip_wire.hpp"

#include <algorithm>
#include <cmath>

#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {

namespace {
/// Range of (x - origin) . dir over the points of face f.
std::pair<double, double> face_extent(const Mesh& m, int f, const Vec3& dir, const Vec3& origin) {
  double lo = 1e300, hi = -1e300;
  for (const int* p = m.face_begin(f); p != m.face_begin(f) + m.face_size(f); ++p) {
    const double s = (m.points[*p] - origin).dot(dir);
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  return {lo, hi};
}
/// The same over the points of cell c.
std::pair<double, double> cell_extent(const Mesh& m, int c, const Vec3& dir, const Vec3& origin) {
  double lo = 1e300, hi = -1e300;
  for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
    const auto [a, b] = face_extent(m, m.cell_faces[k], dir, origin);
    lo = std::min(lo, a), hi = std::max(hi, b);
  }
  return {lo, hi};
}
}  // namespace

TripWire::TripWire(const Mesh& mesh, const TripWireGeometry& g, const std::string& source) : g_(g) {
  Diagnostics d;
  if (!(g.diameter > 0)) d.add(source, "/trip_wire/diameter_m", "a positive wire diameter", format_number(g.diameter));
  if (!(g.drag_coefficient > 0))
    d.add(source, "/trip_wire/drag_coefficient", "a positive drag coefficient", format_number(g.drag_coefficient));
  if (g.patch < 0 || g.patch >= static_cast<int>(mesh.patches.size()) || mesh.patches[g.patch].kind != PatchKind::wall)
    d.add(source, "/trip_wire/patch", "a wall patch of the mesh",
          g.patch < 0 || g.patch >= static_cast<int>(mesh.patches.size()) ? "none" : mesh.patches[g.patch].name);
  d.throw_if_any();
  g_.normal = g.normal.normalized();
  const Patch& wall = mesh.patches[g.patch];
  const Vec3& e = g_.normal;
  // the wall faces the plane cuts (distances along e from the plane): a cell near the wire
  // takes its wall normal from the nearest of them
  std::vector<int> cut_faces;
  for (int f = wall.start; f < wall.start + wall.size; ++f) {
    const auto [lo, hi] = face_extent(mesh, f, e, g_.point);
    if (lo <= 0 && 0 <= hi) cut_faces.push_back(f);
  }
  if (cut_faces.empty())
    throw InputError(source, "/trip_wire/position_m", "a plane that crosses patch '" + wall.name + "'",
                     "a plane at " + format_number(g_.point.dot(e)) + " m along the flow, which misses it");
  for (int c = 0; c < mesh.n_cells; ++c) {
    // a first cut with the plane, widened by d: on a sloping wall the plane leans across
    // the wall-normal columns, and the column is chosen along the wall below
    const auto [lo, hi] = cell_extent(mesh, c, e, g_.point);
    if (!(lo <= g_.diameter && -g_.diameter < hi)) continue;
    int best = -1;
    double best_d2 = 1e300;
    for (int f : cut_faces) {
      const double d2 = (mesh.C[c] - mesh.Cf[f]).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = f;
    }
    // the cell's wall-normal range from that face, and the part of it below d
    const Vec3 n_in = -mesh.Sf[best] / mesh.magSf[best];  // into the fluid
    auto [ylo, yhi] = cell_extent(mesh, c, n_in, mesh.Cf[best]);
    ylo = std::max(ylo, 0.0);
    if (!(yhi > ylo) || ylo >= g_.diameter) continue;
    const double frac = (std::min(yhi, g_.diameter) - ylo) / (yhi - ylo);
    // the direction along the wall in the stream's sense; the wire's foot on that face,
    // where the plane meets it; the cell belongs to the wire if its extent along the wall
    // holds the foot (half-open: a foot on a mesh line takes one column). Its length along
    // the wall gives the frontal area (its extent along e would overstate it by 1 / cos on
    // a sloping wall, as on a bow)
    Vec3 t = e - e.dot(n_in) * n_in;
    t = t.norm() > 1e-12 ? Vec3(t.normalized()) : e;
    const Vec3 foot = mesh.Cf[best] + t * ((g_.point - mesh.Cf[best]).dot(e) / t.dot(e));
    const auto [tlo, thi] = cell_extent(mesh, c, t, foot);
    if (!(tlo <= 0 && 0 < thi)) continue;
    // the approach velocity: the neighbour across the cell's most upstream face (along the
    // wall)
    int up = -1;
    double most = 0;
    for (int k = mesh.cell_face_offsets[c]; k < mesh.cell_face_offsets[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const bool own = mesh.owner[f] == c;
      const double along = (own ? 1.0 : -1.0) * mesh.Sf[f].dot(t) / mesh.magSf[f];
      if (along < most) most = along, up = f < mesh.n_internal_faces() ? (own ? mesh.neighbour[f] : mesh.owner[f]) : -1;
    }
    if (up < 0)
      throw InputError(source, "/trip_wire/position_m",
                       "a wire with a cell upstream of it (its approach velocity is taken there)",
                       "a wire cell whose upstream face is on the boundary, at " + format_number(mesh.C[c].dot(e)) +
                           " m along the flow");
    cells_.push_back({c, up, mesh.V[c] * frac / (thi - tlo)});
  }
  if (cells_.empty())
    throw InputError(source, "/trip_wire/position_m",
                     "a plane that cuts the boundary-layer cells of patch '" + wall.name + "'",
                     "no cell within " + format_number(g_.diameter) + " m of the wall is cut by it");
}

void TripWire::add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>&, std::vector<double>& sp) const {
  // magnitude from the approach velocity, direction (and the implicit coefficient) from the
  // cell's own: at convergence the force on the fluid is -C_d |u_a|^2 A u / (2 |u|)
  for (const auto& w : cells_) {
    const double ua2 = state.U.c[w.upstream].squaredNorm(), u = state.U.c[w.cell].norm();
    if (u > 1e-300) sp[w.cell] -= 0.5 * g_.drag_coefficient * ua2 / u * w.area / mesh.V[w.cell];
  }
}

std::pair<Vec3, Vec3> TripWire::force_on_wire(const Mesh& mesh, const FlowState& state, const ForceReference& ref) const {
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (const auto& w : cells_) {
    const Vec3& u = state.U.c[w.cell];
    if (u.norm() <= 1e-300) continue;
    // on the wire, along the flow (the opposite of what add() does to the fluid)
    const Vec3 f = 0.5 * ref.rho * g_.drag_coefficient * state.U.c[w.upstream].squaredNorm() * w.area * u.normalized();
    F += f;
    M += (mesh.C[w.cell] - ref.point).cross(f);
  }
  if (ref.wedge) ref.wedge->revolve(ref.point, F, M);
  return {ref.R_BM * F, ref.R_BM * M};
}

double TripWire::frontal_area() const {
  double a = 0;
  for (const auto& w : cells_) a += w.area;
  return a;
}

}  // namespace freerun::cfd
