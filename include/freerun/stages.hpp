#pragma once
// Up-to-date bookkeeping for the pipeline: a stage is a named step with input files,
// parameters and outputs. Before a stage runs, its key is computed from the freerun
// version, the parameters and the content hashes of its input files; after it ran, the
// key and the hashes of its outputs go to `<work>/stages/<name>.json`. A stage whose key
// is unchanged and whose outputs are all present with the recorded hashes is skipped, so
// a rerun after a change redoes exactly the stages the change reaches (a stage's outputs
// are the inputs of the next). An interrupted stage left no record, so it runs again.
//
// A stage whose own work resumes (a CFD run that checkpoints) names its work directory
// as `resume_dir`: the runner marks the directory with the stage's key
// (`<resume_dir>/stage-key.json`) before the stage runs, and empties it first when the mark
// is missing or another key's. So a rerun after an interruption finds the partial work of
// the same inputs and continues it, and a rerun after a change of an input starts afresh.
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
  std::string resume_dir;             ///< work directory kept for a resumed run of the same key ("" none)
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
  /// The stage's key (version, parameters, input hashes).
  std::string key(const StageSpec& s) const;
  /// True when `dir` holds the partial work of a stage with this key (see resume_dir).
  static bool holds_work_of(const std::string& dir, const std::string& key);
  const std::vector<std::pair<std::string, StageOutcome>>& log() const { return log_; }

 private:
  std::string work_;
  std::vector<std::pair<std::string, StageOutcome>> log_;
};

}  // namespace freerun
