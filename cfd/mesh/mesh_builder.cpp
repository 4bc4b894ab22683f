#include "cfd/mesh/mesh_builder.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <unordered_map>

namespace freerun::cfd {

namespace {
struct KeyHash {
  std::size_t operator()(const std::vector<int>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};
}  // namespace

int MeshBuilder::add_patch(const std::string& name, PatchKind kind) {
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (patches_[i].name == name) return static_cast<int>(i);
  patches_.push_back({name, kind, 0, 0});
  return static_cast<int>(patches_.size()) - 1;
}

int MeshBuilder::add_point(const Vec3& p) {
  points.push_back(p);
  return static_cast<int>(points.size()) - 1;
}

int MeshBuilder::begin_cell() { return n_cells_++; }

void MeshBuilder::add_cell_face(const std::vector<int>& pts, int patch) {
  std::vector<int> clean;
  clean.reserve(pts.size());
  for (int p : pts)
    if (clean.empty() || clean.back() != p) clean.push_back(p);
  while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
  // distinct point count
  std::vector<int> s = clean;
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  if (s.size() < 3) return;
  faces_.push_back({std::move(clean), n_cells_ - 1, patch});
}

void MeshBuilder::add_hex(const int v[8], const int ps[6]) {
  begin_cell();
  add_cell_face({v[0], v[4], v[7], v[3]}, ps[0]);
  add_cell_face({v[1], v[2], v[6], v[5]}, ps[1]);
  add_cell_face({v[0], v[1], v[5], v[4]}, ps[2]);
  add_cell_face({v[3], v[7], v[6], v[2]}, ps[3]);
  add_cell_face({v[0], v[3], v[2], v[1]}, ps[4]);
  add_cell_face({v[4], v[5], v[6], v[7]}, ps[5]);
}

Mesh MeshBuilder::build(const std::string& source) const {
  std::unordered_map<std::vector<int>, int, KeyHash> seen;
  seen.reserve(faces_.size());
  struct Internal {
    int own, nei, face;
  };
  std::vector<Internal> internal;
  std::vector<int> partner(faces_.size(), -1);
  Diagnostics d;
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    std::vector<int> key = faces_[i].pts;
    std::sort(key.begin(), key.end());
    auto [it, inserted] = seen.emplace(std::move(key), static_cast<int>(i));
    if (!inserted) {
      const int j = it->second;
      if (j < 0) {
        if (d.size() < 10) d.add(source, "cell " + std::to_string(faces_[i].cell), "faces shared by at most two cells", "a face shared by three or more");
        continue;
      }
      partner[i] = j;
      partner[j] = static_cast<int>(i);
      it->second = -1;
      const int ci = faces_[i].cell, cj = faces_[j].cell;
      if (ci == cj) {
        d.add(source, "cell " + std::to_string(ci), "distinct neighbour cells", "a face shared with itself");
        continue;
      }
      // keep the owner's (lower cell's) orientation
      internal.push_back(ci < cj ? Internal{ci, cj, static_cast<int>(i)} : Internal{cj, ci, j});
    }
  }
  std::vector<std::vector<int>> boundary(patches_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    if (partner[i] >= 0) continue;
    if (faces_[i].patch < 0) {
      if (d.size() < 10)
        d.add(source, "cell " + std::to_string(faces_[i].cell), "every boundary face in a patch",
              "an unmatched face without a patch");
      continue;
    }
    boundary[faces_[i].patch].push_back(static_cast<int>(i));
  }
  d.throw_if_any();
  std::sort(internal.begin(), internal.end(), [](const Internal& a, const Internal& b) {
    return a.own != b.own ? a.own < b.own : a.nei < b.nei;
  });
  Mesh m;
  m.points = points;
  m.n_cells = n_cells_;
  for (const auto& f : internal) {
    m.add_face(faces_[f.face].pts);
    m.owner.push_back(f.own);
    m.neighbour.push_back(f.nei);
  }
  for (std::size_t p = 0; p < patches_.size(); ++p) {
    Patch patch = patches_[p];
    patch.start = m.n_faces();
    patch.size = static_cast<int>(boundary[p].size());
    for (int i : boundary[p]) {
      m.add_face(faces_[i].pts);
      m.owner.push_back(faces_[i].cell);
    }
    m.patches.push_back(patch);
  }
  m.update_geometry();
  return m;
}

Mesh make_box_mesh(const BoxSpec& s, const std::function<Vec3(const Vec3&)>& warp,
                   const std::function<double(int, double)>& grading) {
  MeshBuilder b;
  int ps[6];
  for (int i = 0; i < 6; ++i) ps[i] = b.add_patch(s.names[i], s.kinds[i]);
  const int n[3] = {s.nx, s.ny, s.nz};
  auto id = [&](int i, int j, int k) { return i + (s.nx + 1) * (j + (s.ny + 1) * k); };
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        const int ijk[3] = {i, j, k};
        Vec3 p;
        for (int dir = 0; dir < 3; ++dir) {
          double t = static_cast<double>(ijk[dir]) / n[dir];
          if (grading) t = grading(dir, t);
          p[dir] = s.lo[dir] + t * (s.hi[dir] - s.lo[dir]);
        }
        b.add_point(warp ? warp(p) : p);
      }
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        const int v[8] = {id(i, j, k),         id(i + 1, j, k),         id(i + 1, j + 1, k),
                          id(i, j + 1, k),     id(i, j, k + 1),         id(i + 1, j, k + 1),
                          id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const int tags[6] = {i == 0 ? ps[0] : -1,        i == s.nx - 1 ? ps[1] : -1,
                             j == 0 ? ps[2] : -1,        j == s.ny - 1 ? ps[3] : -1,
                             k == 0 ? ps[4] : -1,        k == s.nz - 1 ? ps[5] : -1};
        b.add_hex(v, tags);
      }
  return b.build("box mesh");
}

}  // namespace freerun::cfd
