// SUNDIALS ARKODE ERKStep 5.x behind the Integrator interface: an explicit embedded
// Runge-Kutta pair with adaptive steps, dense (Hermite) output and ARKODE's root finding.
// The free-running equations of the fast model are not stiff at the time scales a
// manoeuvre resolves, so an explicit pair takes few, cheap steps where CVODE's BDF pays
// for Newton iterations and Jacobians; "arkode-dp5" (Dormand-Prince 5(4)) is what the
// benchmark measures against cvode-bdf.
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rom/integrator.hpp"

namespace freerun::rom {
namespace {

int ark_rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* sys = static_cast<OdeSystem*>(user);
  sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  const double* d = N_VGetArrayPointer(ydot);
  for (std::size_t i = 0; i < sys->size(); ++i)
    if (!(d[i] == d[i])) return 1;  // NaN: recoverable, ARKODE retries with a smaller step
  return 0;
}

int ark_roots(realtype t, N_Vector y, realtype* g, void* user) {
  static_cast<OdeSystem*>(user)->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

ARKODE_ERKTableID table_of(const std::string& method) {
  if (method == "arkode-dp5") return ARKODE_DORMAND_PRINCE_7_4_5;
  if (method == "arkode-bs3") return ARKODE_BOGACKI_SHAMPINE_4_2_3;
  throw std::invalid_argument("unknown ARKODE method '" + method + "'");
}

class ArkodeErkIntegrator final : public Integrator {
 public:
  ArkodeErkIntegrator(OdeSystem& sys, const IntegratorSettings& s) : sys_(sys), s_(s) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(static_cast<sunindextype>(sys.size()), ctx_);
    N_VConst(0.0, y_);
    mem_ = ERKStepCreate(ark_rhs, 0.0, y_, ctx_);
    if (!mem_) throw std::runtime_error("ERKStepCreate failed");
    configure();
  }
  ~ArkodeErkIntegrator() override {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }

  void restart(double t0, const double* y0) override {
    long n = 0, f = 0;
    ERKStepGetNumSteps(mem_, &n);
    ERKStepGetNumRhsEvals(mem_, &f);
    steps_before_ += n;
    rhs_before_ += f;
    std::memcpy(N_VGetArrayPointer(y_), y0, sys_.size() * sizeof(double));
    // ReInit resets every optional input, so the configuration is applied again
    check(ERKStepReInit(mem_, ark_rhs, t0, y_), "ERKStepReInit");
    configure();
    t_ = t0;
  }

  AdvanceResult advance(double t_out, double* y) override {
    AdvanceResult r;
    double t = t_;
    const int flag = ERKStepEvolve(mem_, t_out, y_, &t, ARK_NORMAL);
    r.t = t;
    std::memcpy(y, N_VGetArrayPointer(y_), sys_.size() * sizeof(double));
    if (flag == ARK_ROOT_RETURN) {
      r.status = AdvanceStatus::root;
      r.roots.assign(sys_.root_count(), 0);
      ERKStepGetRootInfo(mem_, r.roots.data());
    } else if (flag < 0) {
      r.status = AdvanceStatus::failure;
      r.message = std::string("ARKODE: ") + ERKStepGetReturnFlagName(flag);
    }
    t_ = t;
    return r;
  }

  long steps() const override {
    long n = 0;
    ERKStepGetNumSteps(mem_, &n);
    return n + steps_before_;
  }
  long rhs_evaluations() const override {
    long n = 0;
    ERKStepGetNumRhsEvals(mem_, &n);
    return n + rhs_before_;
  }
  std::string name() const override { return s_.method; }

 private:
  void configure() {
    check(ERKStepSetUserData(mem_, &sys_), "ERKStepSetUserData");
    check(ERKStepSetTableNum(mem_, table_of(s_.method)), "ERKStepSetTableNum");
    check(ERKStepSStolerances(mem_, s_.rtol, s_.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(mem_, s_.max_steps), "ERKStepSetMaxNumSteps");
    // kinks of the right-hand side (clamped servo rates and plane limits, |v|v cross-flow
    // terms) need more step reductions than the default 7 at tight tolerances
    check(ERKStepSetMaxErrTestFails(mem_, 30), "ERKStepSetMaxErrTestFails");
    if (s_.max_step > 0) check(ERKStepSetMaxStep(mem_, s_.max_step), "ERKStepSetMaxStep");
    if (sys_.root_count() > 0) {
      check(ERKStepRootInit(mem_, static_cast<int>(sys_.root_count()), ark_roots), "ERKStepRootInit");
      std::vector<int> dir(sys_.root_count(), 1);
      check(ERKStepSetRootDirection(mem_, dir.data()), "ERKStepSetRootDirection");
      check(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
    }
  }
  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + ERKStepGetReturnFlagName(flag));
  }
  OdeSystem& sys_;
  IntegratorSettings s_;
  SUNContext ctx_ = nullptr;
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  double t_ = 0.0;
  long steps_before_ = 0, rhs_before_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode_integrator(OdeSystem& system, const IntegratorSettings& s) {
  return std::make_unique<ArkodeErkIntegrator>(system, s);
}

}  // namespace freerun::rom
