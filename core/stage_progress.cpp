#include "freerun/stage_progress.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "freerun/trajectory.hpp"
#include "freerun/version.hpp"

namespace freerun {
namespace {

std::string kind_of(const std::string& stage) { return stage.substr(0, stage.find('-')); }

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

double StageProgress::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string StageProgress::duration(double s) {
  char b[64];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  else
    std::snprintf(b, sizeof b, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  return b;
}

StageProgress::StageProgress(std::ostream& out, std::vector<std::string> planned, std::string times_file, Clock clock)
    : out_(out), planned_(std::move(planned)), times_file_(std::move(times_file)), clock_(std::move(clock)) {
  if (times_file_.empty()) return;
  // a cache of earlier invocations, not an input: an unreadable file only loses the estimate
  std::ifstream in(times_file_);
  if (!in) return;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("stage_seconds") || !j["stage_seconds"].is_object()) return;
  for (const auto& [name, t] : j["stage_seconds"].items())
    if (t.is_number() && t.get<double>() >= 0) times_[name] = t.get<double>();
}

std::size_t StageProgress::index_of(const std::string& stage) const {
  for (std::size_t i = 0; i < planned_.size(); ++i)
    if (planned_[i] == stage) return i;
  return planned_.size();
}

std::string StageProgress::remaining(std::size_t done_through) const {
  std::map<std::string, std::pair<double, int>> kind;  // kind -> (sum, count) of this invocation
  for (const auto& [name, t] : now_) {
    auto& k = kind[kind_of(name)];
    k.first += t;
    ++k.second;
  }
  std::size_t left = 0, untimed = 0;
  double estimate = 0;
  for (std::size_t i = done_through + 1; i < planned_.size(); ++i) {
    ++left;
    const std::string& s = planned_[i];
    if (auto t = times_.find(s); t != times_.end()) {
      estimate += t->second;
    } else if (auto k = kind.find(kind_of(s)); k != kind.end()) {
      estimate += k->second.first / k->second.second;
    } else {
      ++untimed;
    }
  }
  if (left == 0) return "nothing left";
  std::string r = plural(left, "stage", "stages") + " left, ";
  if (untimed == left) return r + "not yet timed";
  r += "about " + duration(estimate);
  if (untimed > 0) r += " and " + std::to_string(untimed) + " not yet timed";
  return r;
}

void StageProgress::save() const {
  if (times_file_.empty()) return;
  write_json_atomic(times_file_, {{"freerun_version", version()}, {"stage_seconds", times_}});
}

void StageProgress::started(const std::string& stage) {
  std::size_t i = index_of(stage);
  if (i == planned_.size()) planned_.push_back(stage);
  start_[stage] = clock_();
  out_ << "[" << i + 1 << "/" << planned_.size() << "] " << stage << " started" << std::endl;
}

void StageProgress::finished(const std::string& stage, StageOutcome outcome) {
  std::size_t i = index_of(stage);
  if (i == planned_.size()) planned_.push_back(stage);
  out_ << "[" << i + 1 << "/" << planned_.size() << "] " << stage;
  if (outcome == StageOutcome::ran) {
    const auto s = start_.find(stage);
    const double t = s != start_.end() ? clock_() - s->second : 0.0;
    now_[stage] = t;
    times_[stage] = t;
    out_ << " ran in " << duration(t);
    save();
  } else {
    out_ << " up to date, skipped";
  }
  out_ << "; " << remaining(i) << std::endl;
}

void StageProgress::failed(const std::string& stage) {
  std::size_t i = index_of(stage);
  const auto s = start_.find(stage);
  out_ << "[" << i + 1 << "/" << planned_.size() << "] " << stage << " failed";
  if (s != start_.end()) out_ << " after " << duration(clock_() - s->second);
  out_ << std::endl;
}

void StageProgress::not_run(const std::string& stage, const std::string& why) {
  std::size_t i = index_of(stage);
  if (i == planned_.size()) planned_.push_back(stage);
  out_ << "[" << i + 1 << "/" << planned_.size() << "] " << stage << " not run: " << why << "; " << remaining(i)
       << std::endl;
}

}  // namespace freerun
