// SUNDIALS CVODE(S) 6.x behind the Integrator interface.
#include <cvodes/cvodes.h>
#include <cvodes/cvodes_diag.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rom/integrator.hpp"

namespace freerun::rom {
namespace {

int cvode_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* sys = static_cast<OdeSystem*>(user);
  sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  const double* d = N_VGetArrayPointer(ydot);
  for (std::size_t i = 0; i < sys->size(); ++i)
    if (!(d[i] == d[i])) return 1;  // NaN: recoverable error, CVODE cuts the step
  return 0;
}

int cvode_roots(realtype t, N_Vector y, realtype* g, void* user) {
  static_cast<OdeSystem*>(user)->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeSystem& sys, const IntegratorSettings& s) : sys_(sys), s_(s) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(static_cast<sunindextype>(sys.size()), ctx_);
    N_VConst(0.0, y_);

    bdf_ = s.method == "cvode-bdf" || s.method == "cvode-diag";
    mem_ = CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_);
    if (!mem_) throw std::runtime_error("CVodeCreate failed");
    check(CVodeInit(mem_, cvode_rhs, 0.0, y_), "CVodeInit");
    check(CVodeSetUserData(mem_, &sys_), "CVodeSetUserData");
    check(CVodeSStolerances(mem_, s.rtol, s.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem_, s.max_steps), "CVodeSetMaxNumSteps");
    if (s.max_step > 0) check(CVodeSetMaxStep(mem_, s.max_step), "CVodeSetMaxStep");
    if (s.method == "cvode-diag") {
      check(CVDiag(mem_), "CVDiag");
    } else if (bdf_) {
      A_ = SUNDenseMatrix(sys.size(), sys.size(), ctx_);
      LS_ = SUNLinSol_Dense(y_, A_, ctx_);
      check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
    } else {
      NLS_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      check(CVodeSetNonlinearSolver(mem_, NLS_), "CVodeSetNonlinearSolver");
    }
    if (sys.root_count() > 0) {
      check(CVodeRootInit(mem_, static_cast<int>(sys.root_count()), cvode_roots), "CVodeRootInit");
      std::vector<int> dir(sys.root_count(), 1);
      check(CVodeSetRootDirection(mem_, dir.data()), "CVodeSetRootDirection");
      check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
    }
  }
  ~CvodeIntegrator() override {
    if (std::getenv("FREERUN_CVODE_STATS")) CVodePrintAllStats(mem_, stderr, SUN_OUTPUTFORMAT_TABLE);
    CVodeFree(&mem_);
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (NLS_) SUNNonlinSolFree(NLS_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }

  void restart(double t0, const double* y0) override {
    long n = 0, f = 0;
    CVodeGetNumSteps(mem_, &n);
    CVodeGetNumRhsEvals(mem_, &f);
    steps_before_ += n;
    rhs_before_ += f;
    std::memcpy(N_VGetArrayPointer(y_), y0, sys_.size() * sizeof(double));
    check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
    t_ = t0;
  }

  AdvanceResult advance(double t_out, double* y) override {
    AdvanceResult r;
    double t = t_;
    const int flag = CVode(mem_, t_out, y_, &t, CV_NORMAL);
    r.t = t;
    std::memcpy(y, N_VGetArrayPointer(y_), sys_.size() * sizeof(double));
    if (flag == CV_ROOT_RETURN) {
      r.status = AdvanceStatus::root;
      r.roots.assign(sys_.root_count(), 0);
      CVodeGetRootInfo(mem_, r.roots.data());
    } else if (flag < 0) {
      r.status = AdvanceStatus::failure;
      r.message = std::string("CVODE: ") + CVodeGetReturnFlagName(flag);
    } else {
      r.status = AdvanceStatus::reached;
    }
    t_ = t;
    return r;
  }

  long steps() const override {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    return n + steps_before_;
  }
  long rhs_evaluations() const override {
    long n = 0;
    CVodeGetNumRhsEvals(mem_, &n);
    return n + rhs_before_;
  }
  std::string name() const override { return s_.method; }

 private:
  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + CVodeGetReturnFlagName(flag));
  }
  OdeSystem& sys_;
  IntegratorSettings s_;
  SUNContext ctx_ = nullptr;
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  SUNNonlinearSolver NLS_ = nullptr;
  bool bdf_ = true;
  double t_ = 0.0;
  long steps_before_ = 0, rhs_before_ = 0;
};

class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(OdeSystem& sys, const IntegratorSettings& s)
      : sys_(sys), h_(s.rk4_step), n_(sys.size()), y_(n_), k1_(n_), k2_(n_), k3_(n_), k4_(n_),
        tmp_(n_), ynew_(n_), fnew_(n_), g_(sys.root_count()), gnew_(sys.root_count()) {}

  void restart(double t0, const double* y0) override {
    t_ = t0;
    y_.assign(y0, y0 + n_);
    if (!g_.empty()) sys_.roots(t_, y_.data(), g_.data());
  }

  AdvanceResult advance(double t_out, double* y) override {
    AdvanceResult r;
    while (t_ < t_out - 1e-14 * std::max(1.0, std::abs(t_out))) {
      const double h = std::min(h_, t_out - t_);
      step(t_, y_, h, ynew_);
      ++steps_;
      if (!g_.empty()) {
        sys_.roots(t_ + h, ynew_.data(), gnew_.data());
        int first = -1;
        double t_root = t_ + h;
        for (std::size_t i = 0; i < g_.size(); ++i) {
          if (!(g_[i] < 0 && gnew_[i] >= 0)) continue;
          const double tr = locate(i, h);
          if (tr < t_root || first < 0) {
            t_root = tr;
            first = static_cast<int>(i);
          }
        }
        if (first >= 0) {
          step(t_, y_, t_root - t_, ynew_);
          t_ = t_root;
          y_ = ynew_;
          sys_.roots(t_, y_.data(), g_.data());
          r.status = AdvanceStatus::root;
          r.roots.assign(g_.size(), 0);
          r.roots[first] = 1;
          r.t = t_;
          std::copy(y_.begin(), y_.end(), y);
          return r;
        }
        g_ = gnew_;
      }
      t_ += h;
      y_ = ynew_;
    }
    r.t = t_;
    std::copy(y_.begin(), y_.end(), y);
    return r;
  }
  long steps() const override { return steps_; }
  long rhs_evaluations() const override { return evals_; }
  std::string name() const override { return "rk4"; }

 private:
  void f(double t, const std::vector<double>& y, std::vector<double>& out) {
    sys_.rhs(t, y.data(), out.data());
    ++evals_;
  }
  void step(double t, const std::vector<double>& y, double h, std::vector<double>& out) {
    f(t, y, k1_);
    for (std::size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + 0.5 * h * k1_[i];
    f(t + 0.5 * h, tmp_, k2_);
    for (std::size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + 0.5 * h * k2_[i];
    f(t + 0.5 * h, tmp_, k3_);
    for (std::size_t i = 0; i < n_; ++i) tmp_[i] = y[i] + h * k3_[i];
    f(t + h, tmp_, k4_);
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = y[i] + h / 6.0 * (k1_[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
  }
  // Root of g_i on [t_, t_ + h] by bisection on the cubic Hermite interpolant of y.
  double locate(std::size_t i, double h) {
    std::vector<double> f0(n_), f1(n_), yi(n_), gi(g_.size());
    f(t_, y_, f0);
    f(t_ + h, ynew_, f1);
    double a = 0, b = 1;
    for (int it = 0; it < 60; ++it) {
      const double s = 0.5 * (a + b);
      const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s),
                   h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
      for (std::size_t k = 0; k < n_; ++k)
        yi[k] = h00 * y_[k] + h10 * h * f0[k] + h01 * ynew_[k] + h11 * h * f1[k];
      sys_.roots(t_ + s * h, yi.data(), gi.data());
      (gi[i] < 0 ? a : b) = s;
    }
    return t_ + 0.5 * (a + b) * h;
  }

  OdeSystem& sys_;
  double h_;
  std::size_t n_;
  double t_ = 0.0;
  std::vector<double> y_, k1_, k2_, k3_, k4_, tmp_, ynew_, fnew_, g_, gnew_;
  long steps_ = 0, evals_ = 0;
};

}  // namespace

bool IntegratorSettings::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!is_integrator_method(method))
    return fail("integrator method must be one of " + integrator_method_list() + ", not '" + method + "'");
  if (!(rtol > 0 && atol > 0)) return fail("tolerances must be positive");
  if (method == "rk4" && !(rk4_step > 0)) return fail("rk4 step must be positive");
  return true;
}

const std::vector<std::string>& integrator_methods() {
  static const std::vector<std::string> m{"cvode-bdf", "cvode-diag", "cvode-adams", "arkode-dp5",
                                          "arkode-bs3", "exprk4", "rk4"};
  return m;
}

bool is_integrator_method(const std::string& method) {
  const auto& m = integrator_methods();
  return std::find(m.begin(), m.end(), method) != m.end();
}

std::string integrator_method_list() {
  std::string out;
  for (const auto& m : integrator_methods()) out += (out.empty() ? "" : ", ") + m;
  return out;
}

std::unique_ptr<Integrator> make_arkode_integrator(OdeSystem& system, const IntegratorSettings& s);
std::unique_ptr<Integrator> make_exponential_integrator(OdeSystem& system, const IntegratorSettings& s);

std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const IntegratorSettings& s) {
  std::string err;
  if (!s.IsValid(&err)) throw std::invalid_argument(err);
  if (s.method == "rk4") return std::make_unique<Rk4Integrator>(system, s);
  if (s.method.rfind("arkode-", 0) == 0) return make_arkode_integrator(system, s);
  if (s.method == "exprk4") return make_exponential_integrator(system, s);
  return std::make_unique<CvodeIntegrator>(system, s);
}

}  // namespace freerun::rom
