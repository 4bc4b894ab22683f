#include "cfd/openfoam/foam_forces.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cfd/openfoam/foam_environment.hpp"

namespace freerun::cfd::openfoam {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> tokens(std::string line) {
  for (char& c : line)
    if (c == '(' || c == ')' || c == '\t' || c == '#') c = ' ';
  std::istringstream s(line);
  std::vector<std::string> out;
  std::string t;
  while (s >> t) out.push_back(t);
  return out;
}

bool parse_double(const std::string& s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

VectorTable read_vector_table(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw FoamError(file + ": no such file (the forces function object wrote nothing)");
  VectorTable t;
  std::vector<std::string> header;
  std::map<std::string, int> col;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto tk = tokens(line);
      if (!tk.empty() && tk[0] == "Time") {
        header = tk;
        col.clear();
        for (std::size_t i = 0; i < tk.size(); ++i) col[tk[i]] = static_cast<int>(i);
      }
      continue;
    }
    if (header.empty())
      throw FoamError(file + " line " + std::to_string(n) +
                      ": expected a header line '# Time total_x ...' before the data, found '" + line + "'");
    for (const char* need : {"total_x", "pressure_x", "viscous_x"})
      if (!col.count(need))
        throw FoamError(file + ": expected a column '" + need + "' in the header, found '" +
                        [&] { std::string h; for (auto& x : header) h += x + " "; return h; }() + "'");
    const auto tk = tokens(line);
    if (tk.size() != header.size())
      throw FoamError(file + " line " + std::to_string(n) + ": expected " + std::to_string(header.size()) +
                      " numbers like the header, found " + std::to_string(tk.size()) +
                      " (a run cut off while writing?)");
    std::vector<double> v(tk.size());
    for (std::size_t i = 0; i < tk.size(); ++i)
      if (!parse_double(tk[i], v[i]))
        throw FoamError(file + " line " + std::to_string(n) + ", column " + header[i] +
                        ": expected a number, found '" + tk[i] + "'");
    auto vec = [&](const std::string& stem) {
      return Vec3(v[col[stem + "_x"]], v[col[stem + "_y"]], v[col[stem + "_z"]]);
    };
    t.time.push_back(v[0]);
    t.total.push_back(vec("total"));
    t.pressure.push_back(vec("pressure"));
    t.viscous.push_back(vec("viscous"));
  }
  if (t.time.empty()) throw FoamError(file + ": no data rows (the run ended before its first step?)");
  return t;
}

ForceHistory read_force_history(const std::string& case_dir, const std::string& name) {
  const fs::path dir = fs::path(case_dir) / "postProcessing" / name;
  if (!fs::is_directory(dir))
    throw FoamError(dir.string() + ": no such folder (the forces function object wrote nothing)");
  std::vector<fs::path> starts;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) starts.push_back(e.path());
  std::sort(starts.begin(), starts.end());
  if (starts.size() != 1) {
    std::string list;
    for (const auto& s : starts) list += " " + s.filename().string();
    throw FoamError(dir.string() + ": expected one start-time folder, found " + std::to_string(starts.size()) +
                    (list.empty() ? "" : " (" + list.substr(1) + ")") +
                    ": stale output of an earlier run; clean postProcessing/ and run the case again");
  }
  for (const auto& e : fs::directory_iterator(starts[0])) {
    const std::string f = e.path().filename().string();
    if (f.rfind("force_", 0) == 0 || f.rfind("moment_", 0) == 0)
      throw FoamError(e.path().string() +
                      ": OpenFOAM ran again into an existing output folder (stale postProcessing); clean "
                      "postProcessing/ and run the case again");
  }
  ForceHistory h;
  h.force_file = (starts[0] / "force.dat").string();
  h.moment_file = (starts[0] / "moment.dat").string();
  const VectorTable f = read_vector_table(h.force_file);
  const VectorTable m = read_vector_table(h.moment_file);
  if (f.time.size() != m.time.size())
    throw FoamError(h.force_file + " and " + h.moment_file + ": expected the same rows, found " +
                    std::to_string(f.time.size()) + " and " + std::to_string(m.time.size()));
  h.time = f.time;
  h.force = f.total;
  h.pressure_force = f.pressure;
  h.viscous_force = f.viscous;
  h.moment = m.total;
  h.pressure_moment = m.pressure;
  h.viscous_moment = m.viscous;
  return h;
}

}  // namespace freerun::cfd::openfoam
