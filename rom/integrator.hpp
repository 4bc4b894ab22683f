#pragma once
// ODE integration behind one small interface (MFEM's ODESolver idea): SUNDIALS CVODE
// (Hindmarsh et al. 2005; BDF with a dense direct solver, or Adams-Moulton with
// fixed-point iteration) is the production integrator, with its root finding locating
// events to round-off; a classical fixed-step RK4 with Hermite-interpolated root location
// is the reference implementation the tests compare against. ARKODE's explicit embedded
// Runge-Kutta pairs (ERKStep, same root finding) are the fast choice for the non-stiff
// free-running equations.
//
// Events: root functions g_i(t, y) that cross zero upwards. advance() stops at the first
// root (or at t_out); after the caller changes the equations at an event it calls
// restart() at the same time and state.
#include <memory>
#include <string>
#include <vector>

namespace freerun::rom {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  virtual std::size_t root_count() const { return 0; }
  virtual void roots(double t, const double* y, double* g) { (void)t, (void)y, (void)g; }
  /// The diagonal of the linear part that "exprk4" integrates exactly, at (t, y) with
  /// ydot = rhs(t, y): rows whose right-hand side is, locally, L_i y_i plus terms that do
  /// not depend on y_i (a first-order lag, for example); 0 elsewhere (the default).
  virtual void stiff_diagonal(double t, const double* y, const double* ydot, double* L) {
    (void)t, (void)y, (void)ydot;
    for (std::size_t i = 0; i < size(); ++i) L[i] = 0.0;
  }
};

struct IntegratorSettings {
  std::string method = "cvode-bdf";  ///< one of integrator_methods()
  double rtol = 1e-8;
  double atol = 1e-10;
  double rk4_step = 1e-3;            ///< s, rk4 only
  double max_step = 0.0;             ///< s, 0: no limit (cvode)
  long max_steps = 1000000;
  bool IsValid(std::string* error) const;
};

enum class AdvanceStatus { reached, root, failure };

struct AdvanceResult {
  AdvanceStatus status = AdvanceStatus::reached;
  double t = 0.0;
  std::vector<int> roots;  ///< per root function: 1 if it crossed at t
  std::string message;     ///< on failure
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Start (or restart after a discontinuity) at t0, y0.
  virtual void restart(double t0, const double* y0) = 0;
  /// Integrate towards t_out; y receives the state at the returned time.
  virtual AdvanceResult advance(double t_out, double* y) = 0;
  virtual long steps() const = 0;
  virtual long rhs_evaluations() const = 0;
  virtual std::string name() const = 0;
};

/// The methods: "cvode-bdf" (BDF, dense Newton), "cvode-diag" (BDF, diagonal Jacobian),
/// "cvode-adams" (Adams-Moulton, fixed point), "arkode-dp5" / "arkode-bs3" (ARKODE explicit
/// embedded pairs: Dormand-Prince 5(4), Bogacki-Shampine 3(2)), "exprk4" (adaptive
/// exponential RK4 with the system's stiff diagonal, exponential_integrator.cpp), "rk4"
/// (fixed-step reference).
const std::vector<std::string>& integrator_methods();
bool is_integrator_method(const std::string& method);
std::string integrator_method_list();  ///< "cvode-bdf, cvode-diag, ..." for messages

/// One of integrator_methods(); throws std::invalid_argument for another name.
std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const IntegratorSettings& s);

}  // namespace freerun::rom
