#include "cfd/numerics/rotating_frame.hpp"

namespace freerun::cfd {

void RotatingFrameSource::add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su,
                              std::vector<double>&) const {
  const Vec3& w = frame_.omega;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < mesh.n_cells; ++c) {
    const Vec3 r = mesh.C[c] - frame_.axis_point;
    su[c] -= 2.0 * w.cross(state.U.c[c]) + w.cross(w.cross(r));
  }
}

}  // namespace freerun::cfd
