// native_captive PROGRAMME SETTINGS OUT: a captive programme on freerun's native engine
// (cfd/drivers/captive_runner.hpp, settings "cfd_captive"), for the cross-code comparison with the
// OpenFOAM backend (written before `freerun cfd captive --engine native` was wired; kept
// so that bench/openfoam/crosscheck.sh runs as it did). Prints one
// line per run: name, status, wall time, message.
#include <cstdio>
#include <exception>

#include "cfd/drivers/captive_runner.hpp"
#include "freerun/input_error.hpp"

int main(int argc, char** argv) {
  using namespace freerun;
  if (argc != 4) {
    std::fprintf(stderr, "usage: native_captive PROGRAMME SETTINGS OUT\n");
    return 2;
  }
  try {
    const auto prog = identification::load_programme(argv[1]);
    const auto settings = cfd::read_captive_cfd_settings(argv[2]);
    cfd::CaptiveRunOptions o;
    o.output_dir = argv[3];
    o.quiet = true;
    const auto sum = cfd::run_captive_programme(prog, settings, o);
    int failed = 0;
    for (const auto& r : sum.runs) {
      std::printf("%s %s %.2f s, %d iterations: %s\n", r.name.c_str(), cfd::to_string(r.status).c_str(), r.wall_time_s,
                  r.iterations, r.message.c_str());
      failed += r.status == cfd::CaptiveRunStatus::failed;
    }
    return failed ? 3 : 0;
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.message().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
