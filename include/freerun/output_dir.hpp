#pragma once
// Output folders that are whole or absent (issue 27, item 4), and the one lock that keeps
// a second writer away from them.
//
// Two ways to write a `-o` folder, chosen per command:
//
//  - staged (simulate, sweep, montecarlo, captive --model rom, compare, mesh): the command
//    writes into a temporary sibling `.<name>.partial-<pid>` and commit() renames it into
//    place (an atomic exchange with the previous folder, which is then removed). A kill at
//    any moment leaves the previous complete folder, or none; the partial sibling of a
//    killed writer is removed by the next writer.
//
//  - in place (cfd run, cfd simulate, cfd captive, pipeline): these keep checkpoints and
//    per-run or per-stage bookkeeping in their folder so that a rerun skips what is done
//    and resumes what was interrupted; renaming the whole folder would throw that away.
//    The folder holds the completion marker's opposite, `.freerun-incomplete` (pid, host,
//    command), from the moment the command starts writing until commit(); a killed run
//    leaves it, and every reader refuses a folder that holds it (require_complete).
//
// Both take the lock `.<name>.lock` beside the folder (created exclusively; it holds the
// pid, host and start time). A second writer is refused with an InputError naming the
// holder; a lock whose pid is dead on this host is stale, reported on stderr and taken
// over. The lock is released when the OutputDir is destroyed.
#include <string>

namespace freerun {

class OutputDir {
 public:
  enum class Mode { staged, in_place };
  /// Check `final_path` (not a file, its parent creatable), take the lock and prepare the
  /// folder to write. `option` names the option in messages ("-o", "/output"...).
  /// Throws InputError (exit 2) for a path that cannot be a folder or a folder held by
  /// another writer.
  OutputDir(std::string final_path, Mode mode, std::string option = "-o");
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Where to write: the staging folder (staged) or the folder itself (in place).
  const std::string& path() const { return work_; }
  const std::string& final_path() const { return final_; }
  /// Put the result in place: rename the staging folder over the previous result, or
  /// remove the incomplete marker. Without commit() a staged folder is removed at
  /// destruction and an in-place folder keeps its marker.
  void commit();

 private:
  std::string final_, work_, lock_, option_;
  Mode mode_;
  bool committed_ = false;
  bool locked_ = false;
};

/// The marker an in-place writer leaves in a folder until it has finished.
inline constexpr const char* incomplete_marker = ".freerun-incomplete";

/// Refuse (InputError naming the folder) a folder a writer has not finished: it holds
/// the incomplete marker. `what` says what the folder should be ("a run directory",
/// ...). Files and absent paths pass (their loaders report them). Only the folder itself
/// is looked at: the result folders inside a pipeline's folder are each whole when their
/// stage's record says so (freerun/stages.hpp), whether or not the pipeline finished.
void require_complete(const std::string& dir, const std::string& what);

/// An output path given for a file (`-o coefficients.json`): an InputError naming the
/// option when it is a directory or its parent is a file.
void check_output_file(const std::string& path, const std::string& option = "-o");

}  // namespace freerun
