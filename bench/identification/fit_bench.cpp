// Benchmark of the identification (issue 3): the full BB2 term set fitted from the
// standard programme (cases/bb2/programme-standard.json: 110 records, 122 080 samples)
// with 2 % noise, on one core (Ceres and Eigen single-threaded). Target: under 2 s.
//
//   build/bench/bench_identification [--benchmark_filter=...]
//
// Fit: excitation and collinearity checks, three FGLS passes of Ceres, ceres::Covariance.
// Variants: the record-axis blocks QR-compressed (default) or every sample given to Ceres,
// and the Huber loss (one Ceres residual block per sample); the harmonic route; reading
// the 110 records back from CSV.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "freerun/coefficients.hpp"
#include "identification/captive_programme.hpp"
#include "identification/coefficient_fit.hpp"
#include "identification/harmonic_analysis.hpp"
#include "rom/virtual_captive.hpp"

namespace {

using namespace freerun;
using namespace freerun::identification;

const std::vector<CaptiveRecord>& records() {
  static const std::vector<CaptiveRecord> r = [] {
    const auto prog = load_programme(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/programme-standard.json");
    const auto truth = load_coefficients(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/coefficients-provisional.json");
    rom::CaptiveNoise n;
    n.fraction = 0.02;
    n.seed = 2024;
    return rom::run_virtual_captive(prog, truth, n);
  }();
  return r;
}

void fit(benchmark::State& state, FitOptions o) {
  const auto& rec = records();
  FitResult last;
  for (auto _ : state) {
    last = fit_coefficients(rec, o);
    benchmark::DoNotOptimize(last.estimates.data());
  }
  if (!last.ok()) state.SkipWithError(last.message.c_str());
  state.counters["records"] = static_cast<double>(rec.size());
  state.counters["samples"] = static_cast<double>(last.samples);
  state.counters["terms"] = static_cast<double>(last.estimates.size());
  state.counters["ceres_solve_s"] = last.solve_seconds;
  state.counters["covariance_s"] = last.covariance_seconds;
}

void BM_FitStandardProgramme(benchmark::State& state) { fit(state, {}); }
void BM_FitStandardProgrammeEverySampleToCeres(benchmark::State& state) {
  FitOptions o;
  o.compress_blocks = false;
  fit(state, o);
}
void BM_FitStandardProgrammeHuber(benchmark::State& state) {
  FitOptions o;
  o.loss = Loss::huber;
  fit(state, o);
}
void BM_HarmonicRoute(benchmark::State& state) {
  const auto& rec = records();
  for (auto _ : state) benchmark::DoNotOptimize(harmonic_route(rec).estimates.size());
}
void BM_ReadRecords(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "freerun-bench-records";
  std::filesystem::remove_all(dir);
  std::vector<std::string> paths;
  for (const auto& r : records()) paths.push_back(write_record(dir.string(), r));
  for (auto _ : state)
    for (const auto& p : paths) benchmark::DoNotOptimize(read_record(p).samples.size());
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(BM_FitStandardProgramme)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();
BENCHMARK(BM_FitStandardProgrammeEverySampleToCeres)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_FitStandardProgrammeHuber)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_HarmonicRoute)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_ReadRecords)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK_MAIN();
