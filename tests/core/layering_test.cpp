// The floors of docs/architecture.md: every project #include of every source folder points
// to the folder itself or to a floor below it. The table here is the page's table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Floor of a project include such as "cfd/mesh/mesh.hpp" or "freerun/units.hpp"; "" for
// includes that are not the project's (nlohmann/json.hpp, test-local headers).
std::string floor_of_include(const std::string& inc) {
  if (inc.rfind("freerun/", 0) == 0) return "core";
  for (const char* f : {"cfd/mesh/", "cfd/numerics/", "cfd/models/", "cfd/drivers/",
                        "cfd/openfoam/", "rom/", "identification/", "app/"}) {
    const std::string p = f;
    if (inc.rfind(p, 0) == 0) return p.substr(0, p.size() - 1);
  }
  if (inc.rfind("cfd/", 0) == 0) return "cfd/?";  // a cfd header outside the four floors
  return "";
}

}  // namespace

TEST(Layering, EveryFolderIncludesOnlyItselfAndTheFloorsBelow) {
  const std::map<std::string, std::set<std::string>> allowed = {
      {"core", {"core"}},
      {"include/freerun", {"core"}},
      {"identification", {"core", "identification"}},
      {"rom", {"core", "identification", "rom"}},
      {"cfd/mesh", {"core", "cfd/mesh"}},
      {"cfd/numerics", {"core", "cfd/mesh", "cfd/numerics"}},
      {"cfd/models", {"core", "cfd/mesh", "cfd/numerics", "cfd/models"}},
      {"cfd/drivers",
       {"core", "identification", "cfd/mesh", "cfd/numerics", "cfd/models", "cfd/drivers"}},
      {"cfd/openfoam",
       {"core", "identification", "cfd/mesh", "cfd/numerics", "cfd/models", "cfd/drivers",
        "cfd/openfoam"}},
  };
  const fs::path root = FREERUN_SOURCE_DIR;
  const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> violations;
  int files = 0;
  for (const auto& [folder, floors] : allowed) {
    ASSERT_TRUE(fs::is_directory(root / folder)) << folder;
    for (const auto& e : fs::directory_iterator(root / folder)) {
      const auto ext = e.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      ++files;
      std::ifstream in(e.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, include_line)) continue;
        const std::string f = floor_of_include(m[1]);
        if (!f.empty() && !floors.count(f))
          violations.push_back(fs::relative(e.path(), root).string() + ":" + std::to_string(n) +
                               " includes " + m[1].str() + " (floor " + f + ")");
      }
    }
  }
  // the cfd folder holds no sources beside its floors
  for (const auto& e : fs::directory_iterator(root / "cfd")) {
    const auto ext = e.path().extension();
    if (ext == ".cpp" || ext == ".hpp") violations.push_back(e.path().filename().string() +
                                                             " lies in cfd/ outside its floors");
  }
  EXPECT_GT(files, 100);
  for (const auto& v : violations) ADD_FAILURE() << v;
}
