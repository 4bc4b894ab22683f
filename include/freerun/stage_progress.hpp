#pragma once
// Where a pipeline is: one line as each stage starts and one as it ends, numbered against
// the stages the level plans, with the stage's elapsed time and an estimate of what remains.
//
//     [3/11] fast-turn-port-20 started
//     [3/11] fast-turn-port-20 ran in 0.2 s; 8 stages left, about 6 min 40 s
//     [4/11] montecarlo-turn-port-20 up to date, skipped; 7 stages left, about 6 min 30 s
//
// The estimate of a stage still to come is its own time in the last invocation that ran it
// (kept in a times file in the work directory), else the mean time of the stages of its
// kind (the name up to the first '-': "cfd", "fast", ...) that ran in this invocation;
// stages with neither are counted as "not yet timed" rather than guessed.
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "freerun/stages.hpp"

namespace freerun {

class StageProgress {
 public:
  using Clock = std::function<double()>;  ///< seconds, monotonic

  /// `planned`: every stage the level will run, in order. `times_file`: the stages' times
  /// of earlier invocations, read here and rewritten after each stage that ran ("" none).
  StageProgress(std::ostream& out, std::vector<std::string> planned, std::string times_file = "",
                Clock clock = steady_seconds);

  void started(const std::string& stage);
  void finished(const std::string& stage, StageOutcome outcome);
  void failed(const std::string& stage);
  /// A planned stage that will not run (for example after the stage it needs failed).
  void not_run(const std::string& stage, const std::string& why);

  /// "12.3 s", "4 min 05 s", "1 h 02 min".
  static std::string duration(double seconds);
  static double steady_seconds();

  /// Seconds of each stage that ran, this invocation and earlier ones.
  const std::map<std::string, double>& times() const { return times_; }

 private:
  std::size_t index_of(const std::string& stage) const;
  std::string remaining(std::size_t done_through) const;
  void save() const;

  std::ostream& out_;
  std::vector<std::string> planned_;
  std::string times_file_;
  Clock clock_;
  std::map<std::string, double> times_;   ///< remembered times (earlier invocations and this one)
  std::map<std::string, double> now_;     ///< times measured in this invocation
  std::map<std::string, double> start_;   ///< start of each running stage
};

}  // namespace freerun
