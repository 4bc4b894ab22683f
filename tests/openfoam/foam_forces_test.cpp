// The forces function object's output (v1912 layout) read by header; stale output refused.
#include "cfd/openfoam/foam_forces.hpp"

#include "cfd/openfoam/foam_environment.hpp"
#include "test_support.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

std::string row(double t, const Vec3& p, const Vec3& v) {
  std::ostringstream s;
  s.precision(12);
  const Vec3 a = p + v;
  s << t << "\t(" << a.x() << " " << a.y() << " " << a.z() << ")\t(" << p.x() << " " << p.y() << " " << p.z()
    << ")\t(" << v.x() << " " << v.y() << " " << v.z() << ")\n";
  return s.str();
}

TEST(FoamForces, ReadsTheV1912LayoutByItsHeader) {
  const fs::path d = scratch() / "postProcessing" / "forces" / "0";
  write_file(d / "force.dat", dat_header("Force") + row(1, {1, 2, 3}, {0.5, 0.25, 0}) + row(2, {1.5, -2, 0}, {0.5, 0, 0.125}));
  write_file(d / "moment.dat", dat_header("Moment") + row(1, {4, 5, 6}, {0, 0, 1}) + row(2, {-4, 5, 6}, {1, 0, 0}));
  const ForceHistory h = read_force_history(d.parent_path().parent_path().parent_path().string());
  ASSERT_EQ(h.time.size(), 2u);
  EXPECT_EQ(h.time[1], 2);
  EXPECT_NEAR((h.force[0] - Vec3(1.5, 2.25, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((h.pressure_force[1] - Vec3(1.5, -2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((h.viscous_force[1] - Vec3(0.5, 0, 0.125)).norm(), 0, 1e-12);
  EXPECT_NEAR((h.moment[1] - Vec3(-3, 5, 6)).norm(), 0, 1e-12);
}

TEST(FoamForces, ColumnsAreFoundByNameNotPosition) {
  const fs::path f = scratch() / "force.dat";
  write_file(f, "# Force\n# Time (viscous_x viscous_y viscous_z) (pressure_x pressure_y pressure_z) (total_x total_y total_z)\n"
                "5 (1 0 0) (2 0 0) (3 0 0)\n");
  const VectorTable t = read_vector_table(f.string());
  EXPECT_EQ(t.total[0].x(), 3);
  EXPECT_EQ(t.pressure[0].x(), 2);
  EXPECT_EQ(t.viscous[0].x(), 1);
}

TEST(FoamForces, ACutOffRowNamesTheFileAndLine) {
  const fs::path f = scratch() / "force.dat";
  write_file(f, dat_header("Force") + row(1, {1, 2, 3}, {0, 0, 0}) + "2\t(1 2 3)\t(1 2\n");
  try {
    read_vector_table(f.string());
    FAIL() << "no error";
  } catch (const FoamError& e) {
    EXPECT_NE(std::string(e.what()).find("force.dat line 6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut off"), std::string::npos) << e.what();
  }
}

TEST(FoamForces, NotANumberIsRefused) {
  const fs::path f = scratch() / "force.dat";
  write_file(f, dat_header("Force") + "1\t(nan 0 0)\t(0 0 0)\t(x 0 0)\n");
  EXPECT_THROW(read_vector_table(f.string()), FoamError);
}

TEST(FoamForces, StaleOutputIsRefused) {
  const fs::path c = scratch();
  const fs::path d = c / "postProcessing" / "forces";
  write_file(d / "0" / "force.dat", dat_header("Force") + row(1, {1, 0, 0}, {0, 0, 0}));
  write_file(d / "0" / "moment.dat", dat_header("Moment") + row(1, {1, 0, 0}, {0, 0, 0}));
  EXPECT_NO_THROW(read_force_history(c.string()));
  // a second run into the same folder: OpenFOAM writes force_0.dat beside force.dat
  write_file(d / "0" / "force_0.dat", dat_header("Force") + row(1, {1, 0, 0}, {0, 0, 0}));
  try {
    read_force_history(c.string());
    FAIL() << "no error";
  } catch (const FoamError& e) {
    EXPECT_NE(std::string(e.what()).find("stale"), std::string::npos) << e.what();
  }
  fs::remove(d / "0" / "force_0.dat");
  // a restart from another time: a second start-time folder
  write_file(d / "189" / "force.dat", dat_header("Force") + row(190, {1, 0, 0}, {0, 0, 0}));
  try {
    read_force_history(c.string());
    FAIL() << "no error";
  } catch (const FoamError& e) {
    EXPECT_NE(std::string(e.what()).find("found 2 (0 189)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freerun::cfd::openfoam
