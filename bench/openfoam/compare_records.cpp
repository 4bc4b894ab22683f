// compare_records A B [LABEL_A LABEL_B]: captive records of the same programme from two
// producers (directories of record sidecars), side by side as markdown: static runs by the
// wrench of the last sample, PMM runs by the mean and first harmonic (in phase with the
// oscillating velocity, and in quadrature) of each channel over the recorded cycles
// (identification/harmonic_analysis.hpp). Differences relative to A.
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <vector>

#include "identification/captive_record.hpp"
#include "identification/harmonic_analysis.hpp"

namespace {
using namespace freerun::identification;

const char* channel[6] = {"X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm"};

std::map<std::string, CaptiveRecord> load(const std::string& dir) {
  std::map<std::string, CaptiveRecord> m;
  for (const auto& p : expand_record_paths({dir})) {
    auto r = read_record(p);
    m[r.name] = std::move(r);
  }
  return m;
}

std::string diff(double a, double b, double scale) {
  char s[64];
  if (std::abs(a) < 1e-4 * scale && std::abs(b) < 1e-4 * scale) return "-";
  std::snprintf(s, sizeof s, "%+.1f %%", 100 * (b - a) / std::max(std::abs(a), 1e-300));
  return s;
}

HarmonicFit fit(const CaptiveRecord& r, int c) {
  std::vector<double> t, y;
  for (std::size_t i = r.first_fitted(); i < r.samples.size(); ++i) {
    t.push_back(r.samples[i].t);
    y.push_back(r.samples[i].tau(c));
  }
  return harmonic_fit(t, y, r.run.omega(), 5);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: compare_records A_DIR B_DIR [LABEL_A LABEL_B]\n");
    return 2;
  }
  const std::string la = argc == 5 ? argv[3] : "A", lb = argc == 5 ? argv[4] : "B";
  try {
    const auto A = load(argv[1]), B = load(argv[2]);
    for (const auto& [name, a] : A) {
      const auto it = B.find(name);
      if (it == B.end()) {
        std::printf("%s: only in %s\n\n", name.c_str(), la.c_str());
        continue;
      }
      const CaptiveRecord& b = it->second;
      double scale = 0;
      for (const auto& s : a.samples) scale = std::max(scale, s.tau.head<3>().norm());
      if (!is_pmm(a.run.type)) {
        std::printf("%s (%s), last sample\n\n| channel | %s | %s | difference |\n|---|---|---|---|\n", name.c_str(),
                    std::string(test_type_name(a.run.type)).c_str(), la.c_str(), lb.c_str());
        for (int c = 0; c < 6; ++c) {
          const double x = a.samples.back().tau(c), y = b.samples.back().tau(c);
          std::printf("| %s | %.5g | %.5g | %s |\n", channel[c], x, y, diff(x, y, scale).c_str());
        }
      } else {
        std::printf("%s (%s), %g recorded cycle(s): mean, first harmonic in phase with the oscillating velocity "
                    "(cos) and in quadrature (sin)\n\n| channel | | %s | %s | difference |\n|---|---|---|---|---|\n",
                    name.c_str(), std::string(test_type_name(a.run.type)).c_str(), fit(a, 0).cycles, la.c_str(),
                    lb.c_str());
        for (int c = 0; c < 6; ++c) {
          const HarmonicFit x = fit(a, c), y = fit(b, c);
          std::printf("| %s | mean | %.5g | %.5g | %s |\n", channel[c], x.mean, y.mean, diff(x.mean, y.mean, scale).c_str());
          std::printf("| | cos | %.5g | %.5g | %s |\n", x.in_phase, y.in_phase, diff(x.in_phase, y.in_phase, scale).c_str());
          std::printf("| | sin | %.5g | %.5g | %s |\n", x.quadrature, y.quadrature,
                      diff(x.quadrature, y.quadrature, scale).c_str());
        }
      }
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
