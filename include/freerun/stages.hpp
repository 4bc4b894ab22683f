#pragma once
// Up-to-date bookkeeping for the pipeline: a stage is a named step with input files,
// parameters and outputs. Before a stage runs, its key is computed from the freerun
// version, the parameters and the content hashes of its input files; after it ran, the
// key and the hashes of its outputs go to `<work>/stages/<name>.json`. A stage whose key
// is unchanged and whose outputs are all present with the recorded hashes is skipped, so
// a rerun after a change redoes exactly the stages the change reaches (a stage's outputs
// are the inputs of the next). An interrupted stage left no record, so it runs again.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace freerun {

struct StageSpec {
  std::string name;
  std::vector<std::string> inputs;    ///< files or directories the stage reads
  nlohmann::json parameters;          ///< everything else that decides its result
  std::vector<std::string> outputs;   ///< files or directories it writes
  std::function<void()> run;
};

enum class StageOutcome { ran, skipped };

class StageRunner {
 public:
  explicit StageRunner(std::string work_dir);
  /// Run the stage unless it is up to date (or `force`).
  StageOutcome run(const StageSpec& s, bool force = false);
  /// Hash of a file, or of a directory's files (relative names and contents), "" if absent.
  static std::string path_hash(const std::string& path);
  const std::vector<std::pair<std::string, StageOutcome>>& log() const { return log_; }

 private:
  std::string key(const StageSpec& s) const;
  std::string work_;
  std::vector<std::pair<std::string, StageOutcome>> log_;
};

}  // namespace freerun
