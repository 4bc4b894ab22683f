#include "cfd/mesh/cyclic_pairing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {

Eigen::Matrix3d rotation_about(const Vec3& axis, double alpha) {
  return Eigen::AngleAxisd(alpha, axis.normalized()).toRotationMatrix();
}

namespace {
std::string vec_text(const Vec3& v) {
  return "(" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + ")";
}
}  // namespace

CyclicPairing pair_cyclic_patches(const Mesh& m, const std::string& a, const std::string& b,
                                  const Vec3& axis_point, const Vec3& axis, double alpha,
                                  const std::string& source, double tolerance) {
  CyclicPairing c;
  c.patch_a = m.find_patch(a);
  c.patch_b = m.find_patch(b);
  if (c.patch_a < 0) throw InputError(source, "patch " + a, "a patch of the mesh", "none");
  if (c.patch_b < 0) throw InputError(source, "patch " + b, "a patch of the mesh", "none");
  const Patch& A = m.patches[c.patch_a];
  const Patch& B = m.patches[c.patch_b];
  if (A.size != B.size)
    throw InputError(source, "patches " + a + " and " + b, "the same number of faces on both sides of a cyclic pair",
                     std::to_string(A.size) + " and " + std::to_string(B.size));
  c.R = rotation_about(axis, alpha);
  c.axis_point = axis_point;
  // bucket B's centres on a grid of the typical face size for the nearest-face search
  double h = 0;
  for (int i = 0; i < B.size; ++i) h = std::max(h, std::sqrt(m.magSf[B.start + i]));
  h = std::max(h, 1e-300);
  using Key = std::array<long, 3>;
  std::map<Key, std::vector<int>> grid;
  auto key = [&](const Vec3& x) {
    return Key{static_cast<long>(std::floor(x.x() / h)), static_cast<long>(std::floor(x.y() / h)),
               static_cast<long>(std::floor(x.z() / h))};
  };
  for (int i = 0; i < B.size; ++i) grid[key(m.Cf[B.start + i])].push_back(B.start + i);
  c.partner_of_a.assign(A.size, -1);
  c.partner_of_b.assign(B.size, -1);
  for (int i = 0; i < A.size; ++i) {
    const int fa = A.start + i;
    const Vec3 target = c.R * (m.Cf[fa] - axis_point) + axis_point;
    const Key k = key(target);
    int best = -1;
    double dist = 1e300;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(Key{k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (int fb : it->second)
            if (const double d = (m.Cf[fb] - target).norm(); d < dist) dist = d, best = fb;
        }
    const double size = std::sqrt(m.magSf[fa]);
    if (best < 0 || dist > tolerance * size)
      throw InputError(source, "patch " + a + ", face " + std::to_string(i),
                       "a face of patch " + b + " at the face centre turned by " + format_number(alpha * 180 / 3.14159265358979323846) +
                           " deg, " + vec_text(target),
                       best < 0 ? std::string("none within one face size")
                                : "the nearest at " + format_number(dist) + " m (" + format_number(dist / size) +
                                      " face sizes)");
    if (c.partner_of_b[best - B.start] >= 0)
      throw InputError(source, "patch " + b + ", face " + std::to_string(best - B.start),
                       "one partner on patch " + a, "faces " + std::to_string(c.partner_of_b[best - B.start] - A.start) +
                                                         " and " + std::to_string(i));
    const Vec3 SA = c.R * m.Sf[fa], SB = m.Sf[best];
    const double area = (SA + SB).norm() / m.magSf[fa];
    if (area > 1e3 * tolerance + 1e-9)
      throw InputError(source, "patch " + a + ", face " + std::to_string(i),
                       "the turned area vector opposite to its partner's on " + b,
                       "a mismatch of " + format_number(area) + " of the area");
    c.partner_of_a[i] = best;
    c.partner_of_b[best - B.start] = fa;
    c.max_centre_mismatch = std::max(c.max_centre_mismatch, dist);
    c.max_area_mismatch = std::max(c.max_area_mismatch, area);
  }
  return c;
}

void couple_cyclic(Mesh& m, const CyclicPairing& c) {
  const int ni = m.n_internal_faces(), nb = m.n_faces() - ni;
  CyclicCoupling& cc = m.cyclic;
  if (!cc.any()) {
    cc.partner.assign(nb, -1);
    cc.R.assign(nb, Eigen::Matrix3d::Identity());
    cc.neighbour_centre.assign(nb, Vec3::Zero());
    cc.weight.assign(nb, 0.5);
  }
  auto couple = [&](int f, int partner, const Eigen::Matrix3d& R_to_here) {
    const int k = f - ni;
    cc.partner[k] = partner;
    cc.R[k] = R_to_here;
    // the partner's cell centre turned to this side: x' = R (x - x_0) + x_0
    const Vec3 xN = R_to_here * (m.C[m.owner[partner]] - c.axis_point) + c.axis_point;
    cc.neighbour_centre[k] = xN;
    const Vec3 n = m.Sf[f] / std::max(m.magSf[f], 1e-300);
    const double dP = std::abs(n.dot(m.Cf[f] - m.C[m.owner[f]])), dN = std::abs(n.dot(xN - m.Cf[f]));
    cc.weight[k] = dP + dN > 0 ? dN / (dP + dN) : 0.5;
  };
  const Patch& A = m.patches[c.patch_a];
  const Patch& B = m.patches[c.patch_b];
  for (int i = 0; i < A.size; ++i) couple(A.start + i, c.partner_of_a[i], c.R.transpose());
  for (int i = 0; i < B.size; ++i) couple(B.start + i, c.partner_of_b[i], c.R);
}

}  // namespace freerun::cfd
