#include "freerun/stages.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "freerun/content_hash.hpp"
#include "freerun/json_input.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/version.hpp"

namespace freerun {
namespace fs = std::filesystem;

StageRunner::StageRunner(std::string work_dir) : work_(std::move(work_dir)) {}

std::string StageRunner::path_hash(const std::string& path) {
  if (fs::is_regular_file(path)) return file_hash(path);
  if (!fs::is_directory(path)) return "";
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file()) files.emplace_back(fs::relative(e.path(), path).string(), file_hash(e.path().string()));
  std::sort(files.begin(), files.end());
  nlohmann::json j = files;
  return json_hash(j);
}

std::string StageRunner::key(const StageSpec& s) const {
  nlohmann::json k;
  k["version"] = version();
  k["parameters"] = s.parameters;
  for (const auto& in : s.inputs) k["inputs"][in] = path_hash(in);
  return json_hash(k);
}

bool StageRunner::holds_work_of(const std::string& dir, const std::string& key) {
  const std::string mark = dir + "/stage-key.json";
  if (!fs::is_regular_file(mark)) return false;
  try {
    return load_json_file(mark).value("key", std::string()) == key;
  } catch (const std::exception&) {
    return false;  // an unreadable mark: not this key's work
  }
}

StageOutcome StageRunner::run(const StageSpec& s, bool force) {
  const std::string record = work_ + "/stages/" + s.name + ".json";
  const std::string k = key(s);
  if (!force && fs::exists(record)) {
    try {
      const auto j = load_json_file(record);
      bool ok = j.value("key", std::string()) == k;
      for (const auto& out : s.outputs) {
        if (!ok) break;
        const std::string h = path_hash(out);
        ok = !h.empty() && j["outputs"].value(out, std::string()) == h;
      }
      if (ok) {
        log_.emplace_back(s.name, StageOutcome::skipped);
        return StageOutcome::skipped;
      }
    } catch (const InputError&) {
      // an unreadable record: run the stage again
    }
  }
  fs::remove(record);
  if (!s.resume_dir.empty()) {
    if (!holds_work_of(s.resume_dir, k)) fs::remove_all(s.resume_dir);
    fs::create_directories(s.resume_dir);
    write_json_atomic(s.resume_dir + "/stage-key.json", {{"stage", s.name}, {"key", k}});
  }
  s.run();
  nlohmann::json j;
  j["stage"] = s.name;
  j["key"] = k;
  j["freerun_version"] = version();
  j["parameters"] = s.parameters;
  for (const auto& in : s.inputs) j["inputs"][in] = path_hash(in);
  for (const auto& out : s.outputs) {
    const std::string h = path_hash(out);
    if (h.empty()) throw std::runtime_error("stage " + s.name + " did not write " + out);
    j["outputs"][out] = h;
  }
  write_json_atomic(record, j);
  log_.emplace_back(s.name, StageOutcome::ran);
  return StageOutcome::ran;
}

}  // namespace freerun
