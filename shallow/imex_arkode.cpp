// SUNDIALS ARKODE adapter for the IMEX friction alternative; see imex_arkode.hpp.
#include "shallow/imex_arkode.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cmath>
#include <ctime>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shallow/source_friction.hpp"

namespace wallforce::shallow {

namespace {

struct Problem {
  Solver* solver;
  const SolverConfig* cfg;
  FrictionStepParams fp;
  double eps;
  std::vector<double> h, q, dh, dq;
  double last_speed = 0.0;
};

template <FrictionKind K>
void friction_force(const Problem& p, const double* h, const double* q, double* dq, std::size_t n) {
  const FrictionModel& m = p.cfg->friction;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(h[i] > p.fp.h_dry)) { dq[i] = 0.0; continue; }
    const double u = q[i] / h[i];
    const double I = p.fp.inertial_factor * std::abs(u) / (h[i] * std::sqrt(h[i]));
    dq[i] = -p.fp.g_cos * friction_mu_of<K>(I, m) * h[i] * u / std::sqrt(u * u + p.eps * p.eps);
  }
}

int f_explicit(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  auto* p = static_cast<Problem*>(data);
  const std::size_t n = p->cfg->grid.n;
  const double* Y = N_VGetArrayPointer(y);
  double* D = N_VGetArrayPointer(ydot);
  p->h.assign(Y, Y + n);
  p->q.assign(Y + n, Y + 2 * n);
  for (double& v : p->h) v = std::max(v, 0.0);  // the flux needs h >= 0; ARK stages may undershoot
  p->last_speed = p->solver->hyperbolic_rhs(p->h, p->q, p->dh, p->dq);
  const double g_sin = p->cfg->model.g_sin();
  for (std::size_t i = 0; i < n; ++i) {
    D[i] = p->dh[i];
    D[n + i] = p->dq[i] + g_sin * p->h[i];
  }
  return 0;
}

int f_implicit(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  auto* p = static_cast<Problem*>(data);
  const std::size_t n = p->cfg->grid.n;
  const double* Y = N_VGetArrayPointer(y);
  double* D = N_VGetArrayPointer(ydot);
  for (std::size_t i = 0; i < n; ++i) D[i] = 0.0;
  switch (p->cfg->friction.kind) {
    case FrictionKind::none: for (std::size_t i = 0; i < n; ++i) D[n + i] = 0.0; break;
    case FrictionKind::coulomb: friction_force<FrictionKind::coulomb>(*p, Y, Y + n, D + n, n); break;
    case FrictionKind::mu_i_law: friction_force<FrictionKind::mu_i_law>(*p, Y, Y + n, D + n, n); break;
    case FrictionKind::mu_i_table: friction_force<FrictionKind::mu_i_table>(*p, Y, Y + n, D + n, n); break;
  }
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("imex_arkode: ") + what + " failed");
}

/// SUNDIALS reports through this instead of printing: the library does no I/O (failures still throw).
void silent(int, const char*, const char*, char*, void*) {}

struct Ark {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Ark() {
    if (mem) ARKStepFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

ImexResult imex_arkode_run(const SolverConfig& config, const std::vector<double>& h0, const std::vector<double>& q0,
                           double t_end, const ImexConfig& imex) {
  if (!(imex.velocity_regularisation > 0.0)) throw std::invalid_argument("imex_arkode: eps must be > 0");
  Solver solver(config, h0, q0);  // owns the semi-discretisation (grid, bed, boundaries, flux kernel)
  const std::size_t n = config.grid.n;
  Problem p{&solver, &config, friction_step_params(config.model, config.friction), imex.velocity_regularisation,
            {}, {}, {}, {}};
  const std::clock_t cpu0 = std::clock();
  Ark ark;
  check(SUNContext_Create(nullptr, &ark.ctx), "SUNContext_Create");
  ark.y = N_VNew_Serial(static_cast<sunindextype>(2 * n), ark.ctx);
  double* Y = N_VGetArrayPointer(ark.y);
  for (std::size_t i = 0; i < n; ++i) {
    Y[i] = h0[i];
    Y[n + i] = q0[i];
  }
  ark.mem = ARKStepCreate(f_explicit, f_implicit, 0.0, ark.y, ark.ctx);
  if (!ark.mem) throw std::runtime_error("imex_arkode: ARKStepCreate failed");
  check(ARKStepSetUserData(ark.mem, &p), "ARKStepSetUserData");
  check(ARKStepSetErrHandlerFn(ark.mem, silent, nullptr), "ARKStepSetErrHandlerFn");
  check(ARKStepSStolerances(ark.mem, imex.rtol, imex.atol), "ARKStepSStolerances");
  check(ARKStepSetTableNum(ark.mem, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ARK324L2SA_ERK_4_2_3), "SetTableNum");
  ark.LS = SUNLinSol_SPGMR(ark.y, SUN_PREC_NONE, 5, ark.ctx);
  check(ARKStepSetLinearSolver(ark.mem, ark.LS, nullptr), "ARKStepSetLinearSolver");
  check(ARKStepSetMaxNumSteps(ark.mem, 100000000), "ARKStepSetMaxNumSteps");

  ImexResult res;
  const double dx = config.grid.dx();
  auto mass = [&] {
    double m = 0;
    for (std::size_t i = 0; i < n; ++i) m += Y[i];
    return m * dx;
  };
  res.mass_initial = mass();
  auto no_through_flow = [](const BoundarySpec& b) {
    return b.kind == BoundaryKind::wall || b.kind == BoundaryKind::periodic;
  };
  const bool closed = no_through_flow(config.left) && no_through_flow(config.right);
  double t = 0.0;
  while (t_end - t > 1e-12 * t_end) {
    // CFL step from the current state's signal speeds (the same rule as the split solver)
    p.h.assign(Y, Y + n);
    p.q.assign(Y + n, Y + 2 * n);
    const double speed = solver.hyperbolic_rhs(p.h, p.q, p.dh, p.dq);
    const double dt = std::min(config.numerics.cfl * dx / speed, t_end - t);
    check(ARKStepSetFixedStep(ark.mem, dt), "ARKStepSetFixedStep");
    check(ARKStepSetStopTime(ark.mem, t + dt), "ARKStepSetStopTime");
    sunrealtype tr = t;
    check(ARKStepEvolve(ark.mem, t + dt, ark.y, &tr, ARK_NORMAL), "ARKStepEvolve");
    t = tr;
    ++res.steps;
    res.max_cfl = std::max(res.max_cfl, speed * dt / dx);
    require_step_budget(res.steps, t, t_end, t / static_cast<double>(res.steps), RunOptions{}.max_steps, config.numerics.cfl);
    // the same in-run invariants as the split solver: h >= 0 (this method is not SSP, so it can fail
    // here at fronts), finite fields, and the mass balance where no boundary lets mass through
    for (std::size_t i = 0; i < n; ++i)
      if (!(Y[i] >= -1e-13 * res.mass_initial / config.grid.length) || !std::isfinite(Y[n + i])) {
        std::ostringstream os;
        os.precision(17);
        os << "imex_arkode invariant violated (h < 0 or non-finite) at t = " << t << " s, cell " << i
           << " (x = " << config.grid.x_center(i) << " m): h = " << Y[i] << " m, q = " << Y[n + i] << " m^2/s";
        throw InvariantViolation(os.str());
      }
    if (closed && std::abs(mass() - res.mass_initial) > 64.0 * 2.2e-16 * static_cast<double>(n) * res.mass_initial) {
      std::ostringstream os;
      os.precision(17);
      os << "imex_arkode invariant violated (mass balance) at t = " << t << " s: mass " << mass() << " m^2, initial "
         << res.mass_initial << " m^2";
      throw InvariantViolation(os.str());
    }
  }
  res.h.assign(Y, Y + n);
  res.q.assign(Y + n, Y + 2 * n);
  res.mass_final = mass();
  long nfe = 0, nfi = 0, nni = 0;
  ARKStepGetNumRhsEvals(ark.mem, &nfe, &nfi);
  ARKStepGetNumNonlinSolvIters(ark.mem, &nni);
  res.explicit_evaluations = nfe;
  res.implicit_evaluations = nfi;
  res.newton_iterations = nni;
  res.cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return res;
}

}  // namespace wallforce::shallow
