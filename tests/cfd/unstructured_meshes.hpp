#pragma once
// Unstructured test meshes for the CFD tests:
//  - gmsh_box: a box of n x n x n bricks (n x n x layers if given) written as a gmsh 4.1 ASCII file, cut into
//    hexahedra, prisms (two per brick), tetrahedra (the Kuhn split, six per brick,
//    conforming) or a mix of hexahedra with bricks of six pyramids about a centre node;
//  - perturbed_box: the unit cube of n^3 hexahedra with every interior point moved by a
//    deterministic pseudo-random offset of up to `amplitude` cell sizes per coordinate
//    (skewed, non-orthogonal hexahedra with non-planar faces, no smoothness);
//  - split_hex_box: the unit cube of n^3 hexahedra with the cells of the central box
//    [1/4, 3/4]^3 split as snappyHexMesh's refinement does (2 x 2 x 2 by default, or
//    in chosen directions only): the coarse hexahedra beside them become polyhedra
//    whose side is split into four (or two) faces, and the faces of coarse cells along
//    the refinement's edges carry the hanging points (pentagons, hexagons).
// Patches xmin, xmax, ymin, ymax, zmin, zmax.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cfd/mesh/mesh_builder.hpp"

namespace freerun::cfd::test {

enum class Cells { hex, prism, tet, hex_pyramid };
inline const std::array<const char*, 6> side_names = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

// A box lo..hi of n x n x n bricks as a gmsh 4.1 ASCII file. Surface elements are the cell
// faces on the box's sides (the element's nodes on that side), in physical groups named
// by side_names.
inline std::string gmsh_box(int n, Cells kind, const Vec3& lo, const Vec3& hi, int layers = 0) {
  const int nz = layers > 0 ? layers : n;  // bricks in z
  std::vector<Vec3> nodes;
  std::map<std::array<int, 3>, long> grid;  // (i, j, k) -> node tag
  auto node = [&](const Vec3& p) {
    nodes.push_back(p);
    return static_cast<long>(nodes.size());
  };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        grid[{i, j, k}] = node(lo + Vec3(i, j, k * static_cast<double>(n) / nz).cwiseProduct(hi - lo) / n);
  std::map<int, std::vector<std::vector<long>>> vol;  // gmsh type -> elements
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // brick corners in gmsh's hexahedron order: 0-3 at z-, counter-clockwise from +z
        const std::array<long, 8> h = {grid[{i, j, k}],         grid[{i + 1, j, k}],     grid[{i + 1, j + 1, k}],
                                       grid[{i, j + 1, k}],     grid[{i, j, k + 1}],     grid[{i + 1, j, k + 1}],
                                       grid[{i + 1, j + 1, k + 1}], grid[{i, j + 1, k + 1}]};
        const bool pyramids = kind == Cells::hex_pyramid && (i + j + k) % 2 == 1;
        if (kind == Cells::hex || (kind == Cells::hex_pyramid && !pyramids)) {
          vol[5].push_back({h.begin(), h.end()});
        } else if (kind == Cells::prism) {  // split by the vertical plane through edge 0-4 and 2-6
          vol[6].push_back({h[0], h[1], h[2], h[4], h[5], h[6]});
          vol[6].push_back({h[0], h[2], h[3], h[4], h[6], h[7]});
        } else if (kind == Cells::tet) {  // Kuhn: the six paths from corner 0 to corner 6
          const int paths[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
          for (const auto& t : paths) {
            std::vector<long> e = {h[t[0]], h[t[1]], h[t[2]], h[t[3]]};
            // gmsh's positive orientation: (1 - 0) x (2 - 0) . (3 - 0) > 0
            const Vec3 a = nodes[e[1] - 1] - nodes[e[0] - 1], b = nodes[e[2] - 1] - nodes[e[0] - 1],
                       c = nodes[e[3] - 1] - nodes[e[0] - 1];
            if (a.cross(b).dot(c) < 0) std::swap(e[1], e[2]);
            vol[4].push_back(e);
          }
        } else {  // six pyramids on the brick's faces, apex at its centre
          const long apex = node(lo + (Vec3(i, j, k * static_cast<double>(n) / nz) + Vec3(0.5, 0.5, 0.5 * n / nz)).cwiseProduct(hi - lo) / n);
          const int bases[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
          for (const auto& q : bases) {
            std::vector<long> e = {h[q[0]], h[q[1]], h[q[2]], h[q[3]], apex};
            // gmsh's orientation: the apex on the side of (1 - 0) x (3 - 0)
            const Vec3 b0 = nodes[e[0] - 1];
            if ((nodes[e[1] - 1] - b0).cross(nodes[e[3] - 1] - b0).dot(nodes[apex - 1] - b0) < 0) std::swap(e[1], e[3]);
            vol[7].push_back(e);
          }
        }
      }
  // boundary faces: the element's nodes on each side
  std::map<int, std::map<int, std::vector<std::vector<long>>>> surf;  // side -> type -> elements
  for (const auto& [type, els] : vol)
    for (const auto& e : els)
      for (int side = 0; side < 6; ++side) {
        const int ax = side / 2;
        const double v = side % 2 ? hi[ax] : lo[ax];
        std::vector<long> on;
        for (long t : e)
          if (std::abs(nodes[t - 1][ax] - v) < 1e-12) on.push_back(t);
        if (on.size() < 3) continue;
        if (on.size() == 4) {  // order the quad around its centre
          Vec3 c = Vec3::Zero();
          for (long t : on) c += nodes[t - 1] / 4;
          const int u = (ax + 1) % 3, w = (ax + 2) % 3;
          std::sort(on.begin(), on.end(), [&](long a, long b) {
            return std::atan2(nodes[a - 1][w] - c[w], nodes[a - 1][u] - c[u]) <
                   std::atan2(nodes[b - 1][w] - c[w], nodes[b - 1][u] - c[u]);
          });
        }
        surf[side][on.size() == 3 ? 2 : 3].push_back(on);
      }
  std::ostringstream o;
  o.precision(17);
  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n7\n";
  for (int s = 0; s < 6; ++s) o << "2 " << s + 1 << " \"" << side_names[s] << "\"\n";
  o << "3 7 \"fluid\"\n$EndPhysicalNames\n$Entities\n0 0 6 1\n";
  for (int s = 0; s < 6; ++s) o << s + 1 << " 0 0 0 1 1 1 1 " << s + 1 << " 0\n";
  o << "1 0 0 0 1 1 1 1 7 6 1 2 3 4 5 6\n$EndEntities\n";
  o << "$Nodes\n1 " << nodes.size() << " 1 " << nodes.size() << "\n3 1 0 " << nodes.size() << "\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) o << i + 1 << "\n";
  for (const auto& p : nodes) o << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
  o << "$EndNodes\n";
  long nel = 0, blocks = 0;
  for (const auto& [s, by] : surf)
    for (const auto& [t, els] : by) nel += els.size(), ++blocks;
  for (const auto& [t, els] : vol) nel += els.size(), ++blocks;
  o << "$Elements\n" << blocks << ' ' << nel << " 1 " << nel << "\n";
  long tag = 0;
  for (const auto& [s, by] : surf)
    for (const auto& [t, els] : by) {
      o << "2 " << s + 1 << ' ' << t << ' ' << els.size() << "\n";
      for (const auto& e : els) {
        o << ++tag;
        for (long x : e) o << ' ' << x;
        o << "\n";
      }
    }
  for (const auto& [t, els] : vol) {
    o << "3 1 " << t << ' ' << els.size() << "\n";
    for (const auto& e : els) {
      o << ++tag;
      for (long x : e) o << ' ' << x;
      o << "\n";
    }
  }
  o << "$EndElements\n";
  return o.str();
}


/// Deterministic pseudo-random number in [-1, 1] from integer coordinates.
inline double hash_unit(int i, int j, int k, int c) {
  std::uint64_t h = 1469598103934665603ull;
  for (int v : {i, j, k, c}) h = (h ^ static_cast<std::uint64_t>(v + 1000003)) * 1099511628211ull;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return static_cast<double>(h % 2000001ull) / 1000000.0 - 1.0;
}

inline Mesh perturbed_box(int n, double amplitude) {
  BoxSpec s;
  s.nx = s.ny = s.nz = n;
  const double h = 1.0 / n;
  return make_box_mesh(s, [=](const Vec3& p) {
    const int i = static_cast<int>(std::lround(p.x() * n)), j = static_cast<int>(std::lround(p.y() * n)),
              k = static_cast<int>(std::lround(p.z() * n));
    Vec3 q = p;
    const int idx[3] = {i, j, k};
    for (int a = 0; a < 3; ++a)
      if (idx[a] > 0 && idx[a] < n) q[a] += amplitude * h * hash_unit(i, j, k, a);
    return q;
  });
}

/// `split` per direction: 2 splits the central cells in that direction, 1 leaves them.
inline Mesh split_hex_box(int n, std::array<int, 3> split = {2, 2, 2}) {
  // lattice of half cells: coarse cell I spans lattice [2I, 2I + 2]
  const int L = 2 * n;
  auto refined = [&](int I, int J, int K) {
    auto in = [&](int a) { return 4 * a >= n && 4 * a < 3 * n; };
    return in(I) && in(J) && in(K);
  };
  struct Box {
    std::array<int, 3> lo, hi;
  };
  std::vector<Box> cells;
  for (int K = 0; K < n; ++K)
    for (int J = 0; J < n; ++J)
      for (int I = 0; I < n; ++I) {
        const std::array<int, 3> c = {I, J, K};
        if (!refined(I, J, K)) {
          cells.push_back({{2 * I, 2 * J, 2 * K}, {2 * I + 2, 2 * J + 2, 2 * K + 2}});
          continue;
        }
        const std::array<int, 3> st = {2 / split[0], 2 / split[1], 2 / split[2]};
        for (int c2 = 0; c2 < 2; c2 += st[2])
          for (int b2 = 0; b2 < 2; b2 += st[1])
            for (int a2 = 0; a2 < 2; a2 += st[0]) {
              const std::array<int, 3> lo = {2 * c[0] + a2, 2 * c[1] + b2, 2 * c[2] + c2};
              cells.push_back({lo, {lo[0] + st[0], lo[1] + st[1], lo[2] + st[2]}});
            }
      }
  // voxel (unit lattice cube) -> cell; used lattice points: the corners of every cell
  auto vid = [&](int i, int j, int k) { return (k * L + j) * L + i; };
  auto pid = [&](int i, int j, int k) { return (k * (L + 1) + j) * (L + 1) + i; };
  std::vector<int> voxel(L * L * L, -1);
  std::vector<char> used((L + 1) * (L + 1) * (L + 1), 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Box& b = cells[c];
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) voxel[vid(i, j, k)] = static_cast<int>(c);
    for (int k : {b.lo[2], b.hi[2]})
      for (int j : {b.lo[1], b.hi[1]})
        for (int i : {b.lo[0], b.hi[0]}) used[pid(i, j, k)] = 1;
  }
  MeshBuilder mb;
  int patch[6];
  for (int s = 0; s < 6; ++s) patch[s] = mb.add_patch(side_names[s], PatchKind::patch);
  std::map<int, int> point_of;
  auto point = [&](const std::array<int, 3>& q) {
    const int id = pid(q[0], q[1], q[2]);
    auto it = point_of.find(id);
    if (it != point_of.end()) return it->second;
    const int p = mb.add_point(Vec3(q[0], q[1], q[2]) / L);
    point_of[id] = p;
    return p;
  };
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Box& b = cells[c];
    mb.begin_cell();
    for (int ax = 0; ax < 3; ++ax)
      for (int sgn : {-1, 1}) {
        const int u = (ax + 1) % 3, v = (ax + 2) % 3;
        const int plane = sgn < 0 ? b.lo[ax] : b.hi[ax];
        const int outside = sgn < 0 ? plane - 1 : plane;  // voxel layer across the side
        // pieces of the side: rectangles of voxels with the same cell across
        std::map<int, Box> pieces;
        for (int jv = b.lo[v]; jv < b.hi[v]; ++jv)
          for (int iu = b.lo[u]; iu < b.hi[u]; ++iu) {
            int other = -1;
            if (outside >= 0 && outside < L) {
              std::array<int, 3> q;
              q[ax] = outside, q[u] = iu, q[v] = jv;
              other = voxel[vid(q[0], q[1], q[2])];
            }
            auto [it, fresh] = pieces.emplace(other, Box{{iu, jv, 0}, {iu + 1, jv + 1, 0}});
            if (!fresh) {
              Box& r = it->second;
              r.lo[0] = std::min(r.lo[0], iu), r.lo[1] = std::min(r.lo[1], jv);
              r.hi[0] = std::max(r.hi[0], iu + 1), r.hi[1] = std::max(r.hi[1], jv + 1);
            }
          }
        for (const auto& [other, r] : pieces) {
          // corners counter-clockwise about +ax in (u, v), every used lattice point on the edges
          const std::array<std::array<int, 2>, 4> corner = {{{r.lo[0], r.lo[1]}, {r.hi[0], r.lo[1]}, {r.hi[0], r.hi[1]}, {r.lo[0], r.hi[1]}}};
          std::vector<int> poly;
          for (int e = 0; e < 4; ++e) {
            const auto a = corner[e], z = corner[(e + 1) % 4];
            const int len = std::abs(z[0] - a[0]) + std::abs(z[1] - a[1]);
            for (int t = 0; t < len; ++t) {
              std::array<int, 3> q;
              q[ax] = plane;
              q[u] = a[0] + t * (z[0] > a[0] ? 1 : z[0] < a[0] ? -1 : 0);
              q[v] = a[1] + t * (z[1] > a[1] ? 1 : z[1] < a[1] ? -1 : 0);
              if (t == 0 || used[pid(q[0], q[1], q[2])]) poly.push_back(point(q));
            }
          }
          if (sgn < 0) std::reverse(poly.begin(), poly.end());
          mb.add_cell_face(poly, other < 0 ? patch[2 * ax + (sgn > 0)] : -1);
        }
      }
  }
  return mb.build("split-hex box");
}

}  // namespace freerun::cfd::test
