#include "cfd/numerics/forces.hpp"

namespace freerun::cfd {

PatchForces patch_forces(const FvMesh& fm, const FlowState& s, const std::vector<double>& nu_eff, int patch,
                         const ForceReference& ref, const FrameState* frame) {
  const Mesh& m = fm.mesh();
  const Patch& p = m.patches[patch];
  const int ni = m.n_internal_faces();
  PatchForces out;
  out.patch = p.name;
  for (int f = p.start; f < p.start + p.size; ++f) {
    const int k = f - ni, P = m.owner[f];
    const Vec3 n = m.Sf[f] / m.magSf[f];
    const Vec3 Fp = ref.rho * s.p.b[k] * m.Sf[f];
    Vec3 du = s.U.c[P] - s.U.b[k];
    if (frame) du -= frame->w_NM_M.cross(m.C[P] - m.Cf[f]);
    du -= du.dot(n) * n;
    const Vec3 Fv = ref.rho * nu_eff[f] * du * m.magSf[f] / fm.boundary_distance()[k];
    const Vec3 r = m.Cf[f] - ref.point;
    out.pressure_N += Fp;
    out.viscous_N += Fv;
    out.pressure_moment_Nm += r.cross(Fp);
    out.viscous_moment_Nm += r.cross(Fv);
  }
  auto tr = [&](Vec3& v) { v = ref.scale * (ref.R_BM * v); };
  tr(out.pressure_N);
  tr(out.viscous_N);
  tr(out.pressure_moment_Nm);
  tr(out.viscous_moment_Nm);
  return out;
}

}  // namespace freerun::cfd
