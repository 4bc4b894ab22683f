#pragma once
// Grid convergence index (Celik et al. 2008, J. Fluids Eng. 130, 078001; ITTC
// 7.5-03-01-01): from solutions f1 (fine), f2, f3 (coarse) on meshes of representative
// size h1 < h2 < h3, r21 = h2/h1, r32 = h3/h2, the apparent order p solves
//   p = |ln|e32/e21| + q(p)| / ln r21,  q(p) = ln((r21^p - s)/(r32^p - s)),  s = sign(e32/e21)
// by fixed-point iteration; then the extrapolated value f_ext = (r21^p f1 - f2)/(r21^p - 1),
// the approximate relative error e_a21 = |(f1 - f2)/f1|, the extrapolated relative error
// e_ext21 = |(f_ext - f1)/f_ext| and GCI_fine = 1.25 e_a21 / (r21^p - 1).
// Oscillatory convergence (e32/e21 < 0) is reported as such. Monotonic divergence (the
// change grows on refinement, 0 < e32/e21 < 1) has no apparent order: it is reported
// (diverging, note) with p, f_ext and the GCIs left at 0.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace freerun::cfd {

struct GciResult {
  double p = 0;          ///< apparent order
  double f_ext = 0;      ///< Richardson-extrapolated value
  double e_a21 = 0;      ///< approximate relative error, fine-medium
  double e_ext21 = 0;    ///< extrapolated relative error
  double gci_fine = 0;   ///< GCI of the fine solution (fraction)
  double gci_medium = 0; ///< GCI of the medium solution (fraction), 1.25 e_a32 / (r32^p - 1)
  bool oscillatory = false;
  bool diverging = false; ///< monotonic divergence: no order, no GCI
  bool equal = false;     ///< two successive solutions equal: no order, no GCI
  bool converged = true;  ///< fixed-point iteration converged
  std::string note;
};

/// h: representative cell sizes (h = (V/N)^(1/dim)); f: solutions.
GciResult grid_convergence_index(double h1, double h2, double h3, double f1, double f2, double f3);

/// The grid uncertainty of one metric of a fine-medium-coarse series of runs, as an interval
/// about the fine value:
///   monotone convergence: f1 -+ GCI_fine |f1| (the 1.25 safety factor of Celik et al.);
///   oscillatory convergence: f1 -+ (max - min) / 2 of the three solutions (Stern et al.
///     2001, the oscillation's half range);
///   monotonic divergence (no order): [min, max] of the three, marked as such;
///   equal on two meshes: [min, max] of the three;
///   the same on all three (to 1e-9): "unchanged", the value itself.
struct MetricUncertainty {
  std::string name;
  std::array<double, 3> f{};  ///< fine, medium, coarse
  GciResult gci;
  std::string kind;           ///< "monotone", "oscillatory", "diverging", "no order", "unchanged"
  double low = 0, high = 0;   ///< the interval
};

/// Every numeric metric present in all three `metrics` objects (fine, medium, coarse), on
/// meshes of representative sizes h (fine < medium < coarse).
std::vector<MetricUncertainty> metric_grid_uncertainty(const std::array<nlohmann::json, 3>& metrics,
                                                       const std::array<double, 3>& h);

}  // namespace freerun::cfd
