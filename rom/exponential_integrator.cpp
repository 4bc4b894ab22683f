// "exprk4": an adaptive exponential Runge-Kutta integrator for equations whose stiffness
// sits on the diagonal, written for the free-running equations of the fast model.
//
// The BB2 equations are mildly stiff in one place only: each control-plane servo,
// delta' = clamp((delta_c - delta) / tau, +-rate), has the eigenvalue -1/tau = -20 1/s,
// while every other eigenvalue is below about 2 1/s (results/benchmarks/README.md). An
// explicit pair is held to steps of about 0.15 s by that eigenvalue, a BDF pays for Newton
// iterations. Writing y' = L y + N(y) with L the diagonal linear part the system names
// (OdeSystem::stiff_diagonal: -1/tau on the rows of servos that are not rate limited, 0
// elsewhere) and N = f - L y, the exponential integrator treats L exactly and N
// explicitly; N no longer depends on the servo angle where the servo is linear, so the
// step is set by accuracy alone. On rows where L = 0 the method is the classical RK4.
//
// Method: Cox & Matthews (2002), ETDRK4, in the phi-function form of Hochbruck &
// Ostermann (2010, Acta Numerica 19, section 2.3):
//   a  = e^{z/2} y + h/2 phi1(z/2) N(y)                          (t + h/2)
//   b  = e^{z/2} y + h/2 phi1(z/2) N(a)                          (t + h/2)
//   c  = e^{z/2} a + h/2 phi1(z/2) (2 N(b) - N(y))               (t + h)
//   y1 = e^{z} y + h [b1 N(y) + b2 (N(a) + N(b)) + b4 N(c)],     z = h L,
//   b1 = phi1 - 3 phi2 + 4 phi3, b2 = 2 phi2 - 4 phi3, b4 = 4 phi3 - phi2.
// Error estimate: replacing N(c) by N(y1) (the first stage of the next step, so no extra
// evaluation) gives a third-order solution (for L = 0 the classical RK4 with the
// embedded FSAL formula of weights 1/6, 1/3, 1/3, 0, 1/6); their difference
// h b4 (N(y1) - N(c)) is O(h^4), a conservative estimate of the fourth-order step's error.
// That estimate is blind to one error: the quadrature, by RK4's nodes, of a stiff row's
// fast decay in the other rows (a servo released from its rate limit, still far from its
// command); the step is held short enough to resolve such a transient until it has decayed
// below the tolerance (transient_step()).
// Steps are accepted on the weighted RMS norm of CVODE (atol + rtol |y|), the new step
// h (0.9 / err)^(1/4), limited to [0.2, 5] h.
// Dense output and event location: cubic Hermite interpolation between the step ends
// (y and f at both), roots by the Illinois method on it, as CVODE locates them on its
// interpolating polynomial.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rom/integrator.hpp"

namespace freerun::rom {
namespace {

/// phi_1, phi_2, phi_3 of z <= 0 (phi_k(z) = sum_j z^j / (j + k)!), accurate to round-off:
/// the Taylor series for |z| < 1, the closed forms beyond.
void phi123(double z, double& p1, double& p2, double& p3) {
  if (std::abs(z) < 1.0) {
    // Horner on sum_j z^j / (j + k)!, 16 terms: |z|^16 / 19! < 1e-17
    static const auto inv_fact = [] {
      std::array<double, 20> f{};
      double x = 1.0;
      for (int k = 0; k < 20; ++k) f[k] = 1.0 / x, x *= k + 1;
      return f;
    }();
    p1 = p2 = p3 = 0.0;
    for (int j = 15; j >= 0; --j) {
      p1 = p1 * z + inv_fact[j + 1];
      p2 = p2 * z + inv_fact[j + 2];
      p3 = p3 * z + inv_fact[j + 3];
    }
    return;
  }
  const double e = std::exp(z);
  p1 = (e - 1.0) / z;
  p2 = (e - 1.0 - z) / (z * z);
  p3 = (e - 1.0 - z - 0.5 * z * z) / (z * z * z);
}

class ExponentialRk4Integrator final : public Integrator {
 public:
  ExponentialRk4Integrator(OdeSystem& sys, const IntegratorSettings& s)
      : sys_(sys), s_(s), n_(sys.size()), y0_(n_), f0_(n_), y1_(n_), f1_(n_), L_(n_), N0_(n_), Na_(n_),
        Nb_(n_), Nc_(n_), a_(n_), b_(n_), c_(n_), tmp_(n_), yi_(n_), g_(sys.root_count()), gnew_(g_.size()),
        gi_(g_.size()) {}

  void restart(double t0, const double* y0) override {
    t0_ = t1_ = tcur_ = t0;
    y0_.assign(y0, y0 + n_);
    f(t0_, y0_.data(), f0_.data());
    y1_ = y0_;
    f1_ = f0_;
    h_ = initial_step();
    if (!g_.empty()) sys_.roots(tcur_, y0_.data(), g_.data());
    refresh_roots_ = false;
    root_ = -1;
  }

  AdvanceResult advance(double t_out, double* y) override {
    AdvanceResult r;
    if (refresh_roots_) {  // after a root return the caller may have moved its root functions
      refresh_roots_ = false;
      interpolate(tcur_, yi_.data());
      sys_.roots(tcur_, yi_.data(), g_.data());
      find_root();
    }
    while (true) {
      if (root_ >= 0 && t_root_ <= t_out) {
        tcur_ = t_root_;
        interpolate(tcur_, y);
        r.status = AdvanceStatus::root;
        r.roots.assign(g_.size(), 0);
        r.roots[root_] = 1;
        r.t = tcur_;
        root_ = -1;
        refresh_roots_ = true;
        return r;
      }
      if (t_out <= t1_) {
        tcur_ = std::max(tcur_, t_out);
        interpolate(t_out, y);
        r.t = t_out;
        return r;
      }
      if (!step(r)) return r;
      tcur_ = t0_;
      find_root();
    }
  }

  long steps() const override { return steps_; }
  long rhs_evaluations() const override { return evals_; }
  std::string name() const override { return "exprk4"; }

 private:
  /// The earliest upward crossing of a root function in (tcur_, t1_] (g_ holds the values at
  /// tcur_, and receives those at t1_ when there is none), into root_ and t_root_.
  void find_root() {
    root_ = -1;
    if (g_.empty() || !(t1_ > tcur_)) return;
    sys_.roots(t1_, y1_.data(), gnew_.data());
    for (std::size_t i = 0; i < g_.size(); ++i) {
      if (!(g_[i] < 0 && gnew_[i] >= 0)) continue;
      const double tr = locate(i, tcur_, t1_, g_[i], gnew_[i]);
      if (root_ < 0 || tr < t_root_) t_root_ = tr, root_ = static_cast<int>(i);
    }
    if (root_ < 0) g_ = gnew_;
  }

  void f(double t, const double* y, double* out) {
    sys_.rhs(t, y, out);
    ++evals_;
  }
  bool finite(const std::vector<double>& v) const {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  }
  double weight(double y) const { return 1.0 / (s_.atol + s_.rtol * std::abs(y)); }

  double initial_step() const {
    // Hairer, Norsett & Wanner's first guess: 1 % of |y| / |f| in the weighted norm
    double d0 = 0.0, d1 = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double w = weight(y1_[i]);
      d0 += (y1_[i] * w) * (y1_[i] * w);
      d1 += (f1_[i] * w) * (f1_[i] * w);
    }
    double h = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * std::sqrt(d0 / d1);
    if (s_.max_step > 0) h = std::min(h, s_.max_step);
    return h;
  }

  /// One accepted step from (t1_, y1_, f1_); false (with r set) on failure.
  bool step(AdvanceResult& r) {
    t0_ = t1_;
    y0_ = y1_;
    f0_ = f1_;
    sys_.stiff_diagonal(t0_, y0_.data(), f0_.data(), L_.data());
    const double h_transient = transient_step();
    for (int attempt = 0;; ++attempt) {
      if (steps_ + rejected_ >= s_.max_steps || attempt > 60 || h_ < 1e-14 * std::max(1.0, std::abs(t0_))) {
        r.status = AdvanceStatus::failure;
        r.t = t0_;
        r.message = "exprk4: no acceptable step at t = " + std::to_string(t0_) + " s (step " +
                    std::to_string(h_) + " s after " + std::to_string(attempt) + " attempts, " +
                    std::to_string(steps_) + " steps)";
        r.t = tcur_ = t1_ = t0_;
        y1_ = y0_;
        f1_ = f0_;
        return false;
      }
      const double h = std::min(s_.max_step > 0 ? std::min(h_, s_.max_step) : h_, h_transient);
      const double err = try_step(h);
      if (err <= 1.0) {
        ++steps_;
        t1_ = t0_ + h;
        h_ = h * std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.25), 0.2, attempt ? 1.0 : 5.0);
        return true;
      }
      ++rejected_;
      h_ = h * (std::isfinite(err) ? std::clamp(0.9 * std::pow(err, -0.25), 0.2, 0.9) : 0.25);
    }
  }

  /// The longest step that resolves the transients of the stiff rows. A stiff row is a
  /// distance |f_i / L_i| from its quasi-steady value -N_i / L_i, and the distance decays as
  /// e^{L_i t}. The rows with L = 0 integrate that decay by the Simpson-like quadrature of
  /// RK4, whose error on e^{-s/tau} over a step h is about (h / tau)^5 / 2880 of the decay's
  /// integral, and which the error estimate cannot see (its nodes are RK4's). So h is held
  /// to tau (2880 / r)^(1/5), r the distance in units of the row's tolerance, until the
  /// transient has decayed: no limit in a quasi-steady state (r << 1).
  double transient_step() const {
    double h = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      if (L_[i] == 0.0) continue;
      const double tau = 1.0 / std::abs(L_[i]);
      const double r = std::abs(f0_[i]) * tau / (s_.atol + s_.rtol * std::abs(y0_[i]));
      if (r > 0) h = std::min(h, tau * std::pow(2880.0 / r, 0.2));
    }
    return h;
  }

  /// The ETDRK4 step of length h from (t0_, y0_, f0_) into (y1_, f1_); the error norm
  /// (infinite when a stage is not finite).
  double try_step(double h) {
    const double t = t0_;
    // per-row coefficients: E2 = e^{z/2}, P2 = h/2 phi1(z/2), E = e^z, B1, B2, B4 = h b_k(z)
    for (std::size_t i = 0; i < n_; ++i) N0_[i] = f0_[i] - L_[i] * y0_[i];
    auto coeffs = [&](std::size_t i, double& E2, double& P2, double& E, double& B1, double& B2, double& B4) {
      if (L_[i] == 0.0) {
        E2 = E = 1.0, P2 = 0.5 * h, B1 = h / 6.0, B2 = h / 3.0, B4 = h / 6.0;
        return;
      }
      const double z = h * L_[i];
      double p1, p2, p3, q1, q2, q3;
      phi123(0.5 * z, q1, q2, q3);
      phi123(z, p1, p2, p3);
      E2 = std::exp(0.5 * z), P2 = 0.5 * h * q1, E = std::exp(z);
      B1 = h * (p1 - 3 * p2 + 4 * p3), B2 = h * (2 * p2 - 4 * p3), B4 = h * (4 * p3 - p2);
    };
    // the coefficients depend on z = h L_i only; the servos share one L, so compute each
    // distinct value once
    stiff_.clear();
    for (std::size_t i = 0; i < n_; ++i)
      if (L_[i] != 0.0) {
        Coeff c;
        if (!stiff_.empty() && L_[stiff_.back().i] == L_[i]) {
          c = stiff_.back();
        } else {
          coeffs(i, c.E2, c.P2, c.E, c.B1, c.B2, c.B4);
        }
        c.i = i;
        stiff_.push_back(c);
      }
    const double h2 = 0.5 * h, B1 = h / 6.0, B2 = h / 3.0, B4 = h / 6.0;
    auto N = [&](double tt, const std::vector<double>& y, std::vector<double>& out) {
      f(tt, y.data(), out.data());
      for (const auto& c : stiff_) out[c.i] -= L_[c.i] * y[c.i];
    };
    for (std::size_t i = 0; i < n_; ++i) a_[i] = y0_[i] + h2 * N0_[i];
    for (const auto& c : stiff_) a_[c.i] = c.E2 * y0_[c.i] + c.P2 * N0_[c.i];
    N(t + h2, a_, Na_);
    for (std::size_t i = 0; i < n_; ++i) b_[i] = y0_[i] + h2 * Na_[i];
    for (const auto& c : stiff_) b_[c.i] = c.E2 * y0_[c.i] + c.P2 * Na_[c.i];
    N(t + h2, b_, Nb_);
    for (std::size_t i = 0; i < n_; ++i) c_[i] = a_[i] + h2 * (2 * Nb_[i] - N0_[i]);
    for (const auto& c : stiff_) c_[c.i] = c.E2 * a_[c.i] + c.P2 * (2 * Nb_[c.i] - N0_[c.i]);
    N(t + h, c_, Nc_);
    for (std::size_t i = 0; i < n_; ++i) y1_[i] = y0_[i] + B1 * N0_[i] + B2 * (Na_[i] + Nb_[i]) + B4 * Nc_[i];
    for (const auto& c : stiff_)
      y1_[c.i] = c.E * y0_[c.i] + c.B1 * N0_[c.i] + c.B2 * (Na_[c.i] + Nb_[c.i]) + c.B4 * Nc_[c.i];
    if (!finite(y1_)) return std::numeric_limits<double>::infinity();
    f(t + h, y1_.data(), f1_.data());
    if (!finite(f1_)) return std::numeric_limits<double>::infinity();
    // h b4 (N(y1) - N(c)), N(y1) = f1 - L y1
    double sum = 0.0;
    for (std::size_t i = 0; i < n_; ++i) tmp_[i] = B4 * (f1_[i] - Nc_[i]);
    for (const auto& c : stiff_) tmp_[c.i] = c.B4 * (f1_[c.i] - L_[c.i] * y1_[c.i] - Nc_[c.i]);
    for (std::size_t i = 0; i < n_; ++i) {
      const double w = weight(std::max(std::abs(y0_[i]), std::abs(y1_[i])));
      sum += (tmp_[i] * w) * (tmp_[i] * w);
    }
    return std::sqrt(sum / static_cast<double>(n_));
  }

  /// Cubic Hermite interpolant of the last step [t0_, t1_] at t.
  void interpolate(double t, double* y) const {
    const double h = t1_ - t0_;
    if (h <= 0.0 || t >= t1_) {
      std::copy(y1_.begin(), y1_.end(), y);
      return;
    }
    const double s = (t - t0_) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
                 h11 = s * s * (s - 1);
    for (std::size_t k = 0; k < n_; ++k) y[k] = h00 * y0_[k] + h10 * h * f0_[k] + h01 * y1_[k] + h11 * h * f1_[k];
  }

  /// Root of g_i in (ta, tb] with g_i(ta) = ga < 0 <= gb = g_i(tb): Illinois false position on
  /// the interpolant, to a time tolerance of 1e-12 s (relative to the time).
  double locate(std::size_t i, double ta, double tb, double ga, double gb) {
    const double tol = 1e-12 * std::max(1.0, std::abs(tb));
    int side = 0;
    for (int it = 0; it < 100 && tb - ta > tol; ++it) {
      double tm = tb - gb * (tb - ta) / (gb - ga);
      if (!(tm > ta && tm < tb)) tm = 0.5 * (ta + tb);
      interpolate(tm, yi_.data());
      sys_.roots(tm, yi_.data(), gi_.data());
      const double gm = gi_[i];
      if (gm >= 0) {
        tb = tm, gb = gm;
        if (side == 1) ga *= 0.5;
        side = 1;
      } else {
        ta = tm, ga = gm;
        if (side == -1) gb *= 0.5;
        side = -1;
      }
    }
    return tb;
  }

  struct Coeff {
    std::size_t i = 0;
    double E2 = 1, P2 = 0, E = 1, B1 = 0, B2 = 0, B4 = 0;
  };

  OdeSystem& sys_;
  IntegratorSettings s_;
  std::size_t n_;
  double t0_ = 0.0, t1_ = 0.0, tcur_ = 0.0, h_ = 0.0;
  std::vector<double> y0_, f0_, y1_, f1_, L_, N0_, Na_, Nb_, Nc_, a_, b_, c_, tmp_, yi_, g_, gnew_, gi_;
  std::vector<Coeff> stiff_;
  bool refresh_roots_ = false;
  int root_ = -1;         ///< the root function found in the last step, -1: none
  double t_root_ = 0.0;
  long steps_ = 0, rejected_ = 0, evals_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_exponential_integrator(OdeSystem& system, const IntegratorSettings& s) {
  return std::make_unique<ExponentialRk4Integrator>(system, s);
}

}  // namespace freerun::rom
