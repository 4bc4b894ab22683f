// PLOT3D grids (cfd/mesh/plot3d_io.hpp): formatted and unformatted, 2-D and 3-D, round trip;
// the TMR flat plate's 35 x 25 grid as the resource distributes it, with its patches; bad
// files name the file and what was wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cfd/mesh/plot3d_io.hpp"

using namespace freerun::cfd;

namespace {
std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("freerun_plot3d_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Plot3dGrid sheared(int ni, int nj, int nk) {
  Plot3dGrid g;
  g.ni = ni, g.nj = nj, g.nk = nk, g.two_d = nk == 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
        g.xyz.push_back(Vec3(0.1 * i + 0.01 * j, 0.05 * j * j + 0.02, g.two_d ? 0.0 : 0.2 * k + 0.01 * i));
  return g;
}

template <class T>
void put(std::ofstream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
// a Fortran sequential unformatted file: nbl; dims; coordinates (double or single)
void write_unformatted(const Plot3dGrid& g, const std::string& file, bool single, bool with_nbl) {
  std::ofstream o(file, std::ios::binary);
  const int dims = g.two_d ? 2 : 3;
  if (with_nbl) put(o, std::int32_t(4)), put(o, std::int32_t(1)), put(o, std::int32_t(4));
  put(o, std::int32_t(4 * dims)), put(o, std::int32_t(g.ni)), put(o, std::int32_t(g.nj));
  if (dims == 3) put(o, std::int32_t(g.nk));
  put(o, std::int32_t(4 * dims));
  const std::int32_t len = static_cast<std::int32_t>(g.xyz.size() * dims * (single ? 4 : 8));
  put(o, len);
  for (int c = 0; c < dims; ++c)
    for (const auto& p : g.xyz) single ? put(o, static_cast<float>(p[c])) : put(o, p[c]);
  put(o, len);
}
}  // namespace

TEST(Plot3d, FormattedAndUnformattedGridsRoundTrip2dAnd3d) {
  for (int nk : {1, 3}) {
    const Plot3dGrid g = sheared(5, 4, nk);
    const int dims = nk == 1 ? 2 : 3;
    const std::string f = temp_file("g" + std::to_string(nk) + ".p3d");
    write_plot3d(g, f);
    for (const auto& [name, single, nbl] : {std::tuple{"formatted", false, true}, std::tuple{"double", false, true},
                                            std::tuple{"single", true, true}, std::tuple{"double without nbl", false, false}}) {
      std::string file = f;
      if (std::string(name) != "formatted") write_unformatted(g, file = temp_file("u.p3d"), single, nbl);
      const Plot3dGrid r = read_plot3d(file, dims);
      ASSERT_EQ(r.ni, g.ni) << name;
      ASSERT_EQ(r.nj, g.nj) << name;
      ASSERT_EQ(r.nk, g.nk) << name;
      double err = 0;
      for (std::size_t p = 0; p < g.xyz.size(); ++p) err = std::max(err, (r.xyz[p] - g.xyz[p]).norm());
      EXPECT_LT(err, single ? 1e-6 : 1e-15) << name;
    }
  }
  // the 3-D block becomes (ni-1)(nj-1)(nk-1) hexahedra with its six sides as patches
  const Mesh m = plot3d_mesh(sheared(5, 4, 3), {}, 0, "sheared");
  EXPECT_EQ(m.n_cells, 4 * 3 * 2);
  for (const char* s : {"imin", "imax", "jmin", "jmax", "kmin", "kmax"}) EXPECT_GE(m.find_patch(s), 0) << s;
}

TEST(Plot3d, TmrFlatPlateGridHasThePlateFromXZeroToTwoAndTheSymmetryAheadOfIt) {
  const std::string f = std::string(FREERUN_SOURCE_DIR) + "/tests/cfd/data/tmr-flatplate/flatplate_clust2_4levelsdown_35x25.p2dfmt";
  const Plot3dGrid g = read_plot3d(f, 2);
  ASSERT_EQ(g.ni, 35);
  ASSERT_EQ(g.nj, 25);
  EXPECT_NEAR(g.at(0, 0).x(), -0.33333, 1e-9);
  EXPECT_NEAR(g.at(34, 0).x(), 2.0, 1e-9);
  EXPECT_NEAR(g.at(0, 24).y(), 1.0, 1e-9);
  const Mesh m = tmr_flat_plate_mesh(g, f);
  EXPECT_EQ(m.n_cells, 34 * 24);
  auto area = [&](const std::string& name) {
    const int p = m.find_patch(name);
    EXPECT_GE(p, 0) << name;
    double a = 0;
    for (int i = m.patches[p].start; i < m.patches[p].start + m.patches[p].size; ++i) a += m.magSf[i];
    return a;
  };
  // 29 of the 35 points on the plate (the resource's count), so 28 wall faces
  EXPECT_EQ(m.patches[m.find_patch("plate")].size, 28);
  EXPECT_EQ(m.patches[m.find_patch("plate")].kind, PatchKind::wall);
  EXPECT_EQ(m.patches[m.find_patch("symmetry")].kind, PatchKind::symmetry);
  EXPECT_NEAR(area("plate"), 2.0 * 0.01, 1e-12);
  EXPECT_NEAR(area("symmetry"), 0.33333 * 0.01, 1e-12);
  EXPECT_NEAR(area("inflow"), 1.0 * 0.01, 1e-9);
  EXPECT_NEAR(area("outflow"), 1.0 * 0.01, 1e-9);
  EXPECT_NEAR(area("top"), 2.33333 * 0.01, 1e-9);
  EXPECT_NEAR(area("front"), area("back"), 1e-15);
  EXPECT_NEAR(m.total_volume(), 2.33333 * 1.0 * 0.01, 1e-8);
}

TEST(Plot3d, BadFilesNameTheFileAndWhatWasWrong) {
  auto message = [](const std::string& file, int dims) {
    try {
      read_plot3d(file, dims);
    } catch (const freerun::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string f = temp_file("bad.p2dfmt");
  std::ofstream(f) << "1\n3 2\n0 1 2 0 1 2\n0 0 0\n";  // 3 of the 6 y values
  EXPECT_NE(message(f, 2).find(f), std::string::npos) << message(f, 2);
  std::ofstream(f) << "2\n2 2\n0 1 0 1 0 0 1 1\n";  // two blocks
  EXPECT_NE(message(f, 2).find("single block"), std::string::npos) << message(f, 2);
  std::ofstream(f) << "1\n2 2\n0 1 0 x 0 0 1 1\n";
  EXPECT_NE(message(f, 2).find("'x'"), std::string::npos) << message(f, 2);
  EXPECT_NE(message(temp_file("missing.p2dfmt"), 2).find("no such file"), std::string::npos);
}
