#include "cfd/mesh/plot3d_io.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <sstream>

#include "cfd/mesh/mesh_builder.hpp"

namespace freerun::cfd {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& expected, const std::string& found) {
  throw InputError(file, where, expected, found);
}

std::vector<char> slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "", "a readable PLOT3D grid file", "no such file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool looks_unformatted(const std::vector<char>& b) {
  // a Fortran record starts with a 4-byte length: 4 (nbl) or 8 / 12 (the dimensions)
  if (b.size() < 4) return false;
  for (int i = 0; i < 4; ++i)
    if (b[i] == 0) return true;
  return false;
}

void check_dims(const std::string& file, int ni, int nj, int nk) {
  if (ni < 2 || nj < 2 || nk < 1)
    fail(file, "dimensions", "at least 2 points in i and j (1 or more in k)",
         std::to_string(ni) + " x " + std::to_string(nj) + " x " + std::to_string(nk));
}

Plot3dGrid read_formatted(const std::string& file, const std::vector<char>& bytes, int dims) {
  std::string text(bytes.begin(), bytes.end());
  for (auto& ch : text)
    if (ch == 'D' || ch == 'd') ch = 'E';  // Fortran double exponents
  std::istringstream in(text);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      fail(file, "value " + std::to_string(v.size() + 1), "a number", "'" + tok + "'");
    v.push_back(x);
  }
  // with or without the block count: nbl = 1 followed by the dimensions, or the dimensions
  auto n_expected = [&](std::size_t off) -> std::size_t {
    if (v.size() < off + dims) return 0;
    std::size_t n = dims;
    for (int d = 0; d < dims; ++d) n *= static_cast<std::size_t>(std::max(v[off + d], 0.0));
    return off + dims + n;
  };
  std::size_t off = 0;
  if (!v.empty() && v[0] == 1 && n_expected(1) == v.size()) off = 1;
  else if (n_expected(0) != v.size()) {
    if (!v.empty() && v[0] != 1 && n_expected(1) == v.size())
      fail(file, "nbl", "a single block (nbl = 1)", std::to_string(static_cast<long>(v[0])));
    fail(file, "", "nbl, then " + std::to_string(dims) + " dimensions and " + std::to_string(dims) + " coordinate arrays",
         std::to_string(v.size()) + " numbers, which is not such a grid");
  }
  Plot3dGrid g;
  g.two_d = dims == 2;
  g.ni = static_cast<int>(v[off]);
  g.nj = static_cast<int>(v[off + 1]);
  g.nk = dims == 3 ? static_cast<int>(v[off + 2]) : 1;
  check_dims(file, g.ni, g.nj, g.nk);
  const std::size_t n = static_cast<std::size_t>(g.ni) * g.nj * g.nk, s = off + dims;
  g.xyz.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    g.xyz[p] = Vec3(v[s + p], v[s + n + p], dims == 3 ? v[s + 2 * n + p] : 0.0);
  return g;
}

Plot3dGrid read_unformatted(const std::string& file, const std::vector<char>& b, int dims) {
  std::size_t pos = 0;
  auto record = [&]() {
    if (pos + 4 > b.size()) fail(file, "byte " + std::to_string(pos), "a Fortran record marker", "end of file");
    std::int32_t len;
    std::memcpy(&len, b.data() + pos, 4);
    if (len < 0 || pos + 8 + static_cast<std::size_t>(len) > b.size())
      fail(file, "byte " + std::to_string(pos), "a Fortran record within the file", "record length " + std::to_string(len));
    std::int32_t tail;
    std::memcpy(&tail, b.data() + pos + 4 + len, 4);
    if (tail != len)
      fail(file, "byte " + std::to_string(pos), "matching record markers (host byte order)",
           std::to_string(len) + " and " + std::to_string(tail));
    std::vector<char> r(b.begin() + pos + 4, b.begin() + pos + 4 + len);
    pos += 8 + len;
    return r;
  };
  auto ints = [](const std::vector<char>& r) {
    std::vector<std::int32_t> v(r.size() / 4);
    std::memcpy(v.data(), r.data(), v.size() * 4);
    return v;
  };
  auto r = record();
  auto head = ints(r);
  if (head.size() == 1) {
    if (head[0] != 1) fail(file, "nbl", "a single block (nbl = 1)", std::to_string(head[0]));
    head = ints(record());
  }
  if (static_cast<int>(head.size()) != dims)
    fail(file, "dimensions record", std::to_string(dims) + " integers", std::to_string(head.size()));
  Plot3dGrid g;
  g.two_d = dims == 2;
  g.ni = head[0];
  g.nj = head[1];
  g.nk = dims == 3 ? head[2] : 1;
  check_dims(file, g.ni, g.nj, g.nk);
  const std::size_t n = static_cast<std::size_t>(g.ni) * g.nj * g.nk;
  const auto data = record();
  const std::size_t width = data.size() / (n * dims);
  if ((width != 4 && width != 8) || width * n * dims != data.size())
    fail(file, "coordinate record", std::to_string(n * dims) + " reals of 4 or 8 bytes", std::to_string(data.size()) + " bytes");
  auto real = [&](std::size_t idx) {
    if (width == 8) {
      double x;
      std::memcpy(&x, data.data() + 8 * idx, 8);
      return x;
    }
    float x;
    std::memcpy(&x, data.data() + 4 * idx, 4);
    return static_cast<double>(x);
  };
  g.xyz.resize(n);
  for (std::size_t p = 0; p < n; ++p) g.xyz[p] = Vec3(real(p), real(n + p), dims == 3 ? real(2 * n + p) : 0.0);
  return g;
}

}  // namespace

Plot3dGrid read_plot3d(const std::string& file, int dims) {
  if (dims != 2 && dims != 3) fail(file, "dimensions", "2 or 3", std::to_string(dims));
  const auto bytes = slurp(file);
  return looks_unformatted(bytes) ? read_unformatted(file, bytes, dims) : read_formatted(file, bytes, dims);
}

void write_plot3d(const Plot3dGrid& g, const std::string& file) {
  std::ofstream out(file);
  if (!out) fail(file, "", "a writable file", "cannot open");
  out << 1 << '\n' << g.ni << ' ' << g.nj;
  if (!g.two_d) out << ' ' << g.nk;
  out << '\n' << std::setprecision(17);
  for (int c = 0; c < (g.two_d ? 2 : 3); ++c) {
    for (std::size_t p = 0; p < g.xyz.size(); ++p) out << g.xyz[p][c] << ((p + 1) % 4 ? ' ' : '\n');
    out << '\n';
  }
}

Mesh plot3d_mesh(const Plot3dGrid& g, const std::vector<Plot3dPatch>& patches, double thickness, const std::string& source) {
  const int nk = g.two_d ? 2 : g.nk;
  if (!g.two_d && g.nk < 2) fail(source, "dimensions", "kdim of at least 2 for a 3-D grid", std::to_string(g.nk));
  MeshBuilder b;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < g.nj; ++j)
      for (int i = 0; i < g.ni; ++i)
        b.add_point(g.two_d ? Vec3(g.at(i, j).x(), g.at(i, j).y(), k * thickness) : g.at(i, j, k));
  auto id = [&](int i, int j, int k) { return i + g.ni * (j + g.nj * k); };
  static const char* sides[6] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  for (const auto& p : patches) {
    bool ok = false;
    for (const char* s : sides) ok = ok || p.side == s;
    if (!ok) fail(source, "patch " + p.name, "a block side imin imax jmin jmax kmin kmax", "'" + p.side + "'");
  }
  auto patch_of = [&](int side, const int v[4]) {
    double x = 0;
    for (int q = 0; q < 4; ++q) x += b.points[v[q]].x() / 4;
    if (g.two_d && side >= 4) return b.add_patch(side == 4 ? "back" : "front", PatchKind::symmetry);
    for (const auto& p : patches)
      if (p.side == sides[side] && x >= p.x_from && x < p.x_to) return b.add_patch(p.name, p.kind);
    return b.add_patch(sides[side], PatchKind::patch);
  };
  for (int k = 0; k + 1 < nk; ++k)
    for (int j = 0; j + 1 < g.nj; ++j)
      for (int i = 0; i + 1 < g.ni; ++i) {
        const int v[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        if (g.two_d && i == 0 && j == 0) {
          const Vec3 a = b.points[v[1]] - b.points[v[0]], c = b.points[v[3]] - b.points[v[0]];
          if (a.cross(c).z() <= 0)
            fail(source, "grid", "i, j right-handed in x, y (the cells' area positive)", "a left-handed or degenerate first cell");
        }
        int tags[6] = {-1, -1, -1, -1, -1, -1};
        const int fx[6][4] = {{v[0], v[4], v[7], v[3]}, {v[1], v[2], v[6], v[5]}, {v[0], v[1], v[5], v[4]},
                              {v[3], v[7], v[6], v[2]}, {v[0], v[3], v[2], v[1]}, {v[4], v[5], v[6], v[7]}};
        const bool at[6] = {i == 0, i + 2 == g.ni, j == 0, j + 2 == g.nj, k == 0, k + 2 == nk};
        for (int s = 0; s < 6; ++s)
          if (at[s]) tags[s] = patch_of(s, fx[s]);
        b.add_hex(v, tags);
      }
  Mesh m = b.build(source);
  validate_mesh(m, source);
  return m;
}

Mesh tmr_flat_plate_mesh(const Plot3dGrid& g, const std::string& source) {
  if (!g.two_d) fail(source, "grid", "a 2-D grid (the TMR flat plate)", "a 3-D grid");
  return plot3d_mesh(g,
                     {{"imin", "inflow", PatchKind::patch},
                      {"imax", "outflow", PatchKind::patch},
                      {"jmin", "symmetry", PatchKind::symmetry, -1e300, 0.0},
                      {"jmin", "plate", PatchKind::wall, 0.0, 1e300},
                      {"jmax", "top", PatchKind::patch}},
                     0.01, source);
}

}  // namespace freerun::cfd
