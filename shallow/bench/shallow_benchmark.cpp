// Throughput and work-precision figures of the shallow solver; prints markdown tables (docs/shallow.md).
//   shallow_benchmark [--quick] [--png FILE] | --throughput | --stoker   (--throughput: the throughput table only,
//   best of 5; --png: also the work-precision plot, log-log, through gnuplot: docs/shallow_work_precision.png)
// Throughput: cell-stage updates per second on one core (periodic granular flow, 20000 cells).
// Work-precision: L1 depth error against CPU time over a refinement ladder, per scheme variant, on
//   A  the Mangeney et al. (2000) inclined Coulomb dam break (exact solution; kinks and a dry front),
//   B  a smooth perturbed steady-uniform mu*(I) flow on a periodic incline (self-reference: the finest
//      grid of the most accurate variant, averaged onto each grid).
//   D  the Stoker (1957) wet dam break (verification case stoker, exact cell averages), beside Clawpack's
//      figures for the same case (`--stoker`: this table alone, with the time to Clawpack's error).
// Steady path: CVODE backwater profile against the FV run to steady state over the dead zone.
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <ctime>
#include <string>
#include <vector>

#include "calib/rheology_law.hpp"
#include "shallow/imex_arkode.hpp"
#include "shallow/reference_solutions.hpp"
#include "shallow/solver.hpp"
#include "shallow/steady_profile_cvode.hpp"
#include "shallow/verification.hpp"
#include "shallow/wall_force.hpp"


extern char** environ;
using namespace wallforce::shallow;
namespace calib = wallforce::calib;

namespace {
constexpr double deg = M_PI / 180.0;

const char* name(FluxKind f) {
  switch (f) {
    case FluxKind::hll: return "HLL";
    case FluxKind::hll_einfeldt: return "HLL-Einfeldt";
    case FluxKind::hllc: return "HLLC";
    case FluxKind::rusanov: return "Rusanov";
  }
  return "?";
}
const char* name(Limiter l) {
  switch (l) {
    case Limiter::first_order: return "first-order";
    case Limiter::minmod: return "minmod";
    case Limiter::van_leer: return "van Leer";
    case Limiter::mc: return "MC";
  }
  return "?";
}

struct Variant {
  FluxKind flux = FluxKind::hll;
  Limiter limiter = Limiter::minmod;
  TimeIntegrator integrator = TimeIntegrator::ssp_rk2;
  Splitting splitting = Splitting::strang;
  bool imex = false;
  double cfl = NumericsConfig{}.cfl;
  std::string label() const {
    if (imex) return std::string(name(flux)) + " / " + name(limiter) + " / IMEX ARK3(2)4L[2]SA (ARKODE)";
    const char* ti = integrator == TimeIntegrator::ssp_rk2 ? "SSP-RK2" : integrator == TimeIntegrator::ssp_rk3 ? "SSP-RK3" : "MUSCL-Hancock";
    char courant[32] = "";
    if (cfl != NumericsConfig{}.cfl) std::snprintf(courant, sizeof courant, " CFL %.2g", cfl);
    return std::string(name(flux)) + " / " + name(limiter) + " / " + ti + courant + " / " +
           (splitting == Splitting::strang ? "Strang" : "Lie");
  }
};

void apply(const Variant& v, SolverConfig& c) {
  c.numerics.flux = v.flux;
  c.numerics.limiter = v.limiter;
  c.numerics.integrator = v.integrator;
  c.numerics.splitting = v.splitting;
  c.numerics.cfl = v.cfl;
}

// ---- throughput -------------------------------------------------------------------------------------
void throughput(bool quick, int repeats = 3) {
  std::printf("\n## Throughput (one core, periodic granular flow, 20000 cells, %d steps, best of %d)\n\n",
              quick ? 50 : 300, repeats);
  std::printf("| variant | friction | cell-stage updates / wall s | cell-stage updates / CPU s |\n|---|---|---|---|\n");
  struct Row {
    Variant v;
    FrictionKind f;
  };
  const std::vector<Row> rows = {{{}, FrictionKind::mu_i_table},
                                 {{}, FrictionKind::mu_i_law},
                                 {{}, FrictionKind::coulomb},
                                 {{FluxKind::hllc}, FrictionKind::mu_i_table},
                                 {{FluxKind::rusanov}, FrictionKind::mu_i_table},
                                 {{FluxKind::hll, Limiter::minmod, TimeIntegrator::ssp_rk3}, FrictionKind::mu_i_table},
                                 {{FluxKind::hll, Limiter::minmod, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9},
                                  FrictionKind::mu_i_table},
                                 {{FluxKind::hll, Limiter::first_order}, FrictionKind::mu_i_table}};
  for (const Row& r : rows) {
    const std::size_t n = 20000;
    SolverConfig c;
    c.model.theta = 20 * deg;
    c.grid = {0.0, 10.0, n};
    apply(r.v, c);
    c.friction.kind = r.f;
    c.friction.mu_coulomb = std::tan(20.5 * deg);
    c.friction.table = FrictionTable::from_law(c.friction.law, 10.0);
    c.left.kind = c.right.kind = BoundaryKind::periodic;
    std::vector<double> h(n), q(n, 0.02 * 1.03);
    for (std::size_t i = 0; i < n; ++i) h[i] = 0.02 * (1 + 0.05 * std::sin(2 * M_PI * c.grid.x_center(i)));
    // best of three runs: the machine is shared, the best run is the least disturbed one
    double best = 0.0, best_cpu = 0.0;
    for (int rep = 0; rep < repeats; ++rep) {
      Solver s(c, h, q);
      RunOptions o;
      o.t_end = 1e9;
      o.step_limit = quick ? 50 : 300;
      const std::size_t before = s.cell_stage_updates();
      const RunResult res = s.run(o);
      best = std::max(best, res.cell_stage_updates_per_second);
      // per CPU second of this process: what one core delivers when the machine is oversubscribed
      best_cpu = std::max(best_cpu, static_cast<double>(s.cell_stage_updates() - before) / res.cpu_seconds);
    }
    const char* fr = r.f == FrictionKind::mu_i_table ? "mu(I) table" : r.f == FrictionKind::mu_i_law ? "mu(I) law (Eq. 3)" : "Coulomb";
    std::printf("| %s | %s | %.3g | %.3g |\n", r.v.label().c_str(), fr, best, best_cpu);
  }
}

// ---- work-precision A: Mangeney dam break -----------------------------------------------------------
struct Point {
  std::size_t n;
  double error, cpu;
};

Point mangeney(const Variant& v, std::size_t n) {
  const double theta = 30 * deg, delta = 20 * deg, h0 = 1.0, t_end = 0.3, x_left = -1.5, length = 3.9;
  SolverConfig c;
  c.model.theta = theta;
  c.model.beta = 1.0;
  c.grid = {x_left, length, n};
  apply(v, c);
  c.friction.kind = FrictionKind::coulomb;
  c.friction.mu_coulomb = std::tan(delta);
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(n), q(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) h[i] = h0 * std::clamp(-c.grid.x_face(i) / c.grid.dx(), 0.0, 1.0);
  std::vector<double> hn;
  double cpu = 0;
  if (v.imex) {
    const ImexResult r = imex_arkode_run(c, h, q, t_end);
    hn = r.h;
    cpu = r.cpu_seconds;
  } else {
    Solver s(c, h, q);
    RunOptions o;
    o.t_end = t_end;
    cpu = s.run(o).cpu_seconds;
    hn = s.depth();
  }
  const double kg = c.model.g_cos(), m = c.model.g_cos() * (std::tan(theta) - std::tan(delta));
  double e = 0;
  for (std::size_t i = 0; i < n; ++i)
    e += std::abs(hn[i] - reference::mangeney(c.grid.x_center(i), t_end, 0.0, h0, kg, m).h) * c.grid.dx();
  return {n, e / (h0 * length), cpu};
}

// ---- work-precision B: smooth granular periodic flow ------------------------------------------------
std::vector<double> smooth(const Variant& v, std::size_t n, double* cpu) {
  SolverConfig c;
  c.model.theta = 20 * deg;
  c.grid = {0.0, 1.0, n};
  apply(v, c);
  c.friction.kind = FrictionKind::mu_i_law;
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  std::vector<double> h(n), q(n, 0.02 * 1.03);
  const double w = 2 * M_PI;
  for (std::size_t i = 0; i < n; ++i) {
    const double xl = c.grid.x_face(i), xr = xl + c.grid.dx();
    h[i] = 0.02 * (1.0 + 0.05 * (std::cos(w * xl) - std::cos(w * xr)) / (w * c.grid.dx()));
  }
  const double t_end = 0.3;
  if (v.imex) {
    const ImexResult r = imex_arkode_run(c, h, q, t_end);
    *cpu = r.cpu_seconds;
    return r.h;
  }
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = t_end;
  *cpu = s.run(o).cpu_seconds;
  return s.depth();
}

/// One panel of the work-precision PNG: a curve (error against CPU s over the ladder) per variant.
struct Panel {
  std::string title, y_label;
  std::vector<std::pair<std::string, std::vector<Point>>> curves;
};

Panel table(const char* title, const std::vector<Variant>& variants, const std::vector<std::size_t>& ladder,
            const std::function<Point(const Variant&, std::size_t)>& run) {
  Panel panel{title, "L1 error", {}};
  std::printf("\n### %s\n\n| variant | n | L1 error | CPU s | order |\n|---|---|---|---|---|\n", title);
  for (const Variant& v : variants) {
    double prev = 0;
    panel.curves.push_back({v.label(), {}});
    for (std::size_t n : ladder) {
      const Point p = run(v, n);
      panel.curves.back().second.push_back(p);
      char order[32] = "";
      if (prev > 0) std::snprintf(order, sizeof order, "%.2f", std::log2(prev / p.error));
      std::printf("| %s | %zu | %.3e | %.4f | %s |\n", v.label().c_str(), n, p.error, p.cpu, order);
      prev = p.error;
    }
  }
  return panel;
}

/// C: every verification case (shallow/verification.hpp, the examples/verify_*.toml scenes) with the
/// default scheme, over a ladder of its own.
Panel verification_cases(bool quick) {
  Panel panel{"C: verification cases, HLL / minmod / SSP-RK2 / Strang (examples/verify_*.toml)",
              "error (each case: its own measure, docs/shallow.md)", {}};
  struct Case {
    const char* label;
    VerificationCase kind;
    double theta_deg, delta_deg, k;
    std::size_t coarsest;
    bool regularised = true;  // false: h_thin = 0, h_dry = 1e-12 m (as examples/verify_parabolic_cap.toml)
  };
  const std::vector<Case> cases = {{"Ritter dam break", VerificationCase::ritter, 0, 0, 0.8, 100},
                                   {"Mangeney dam break", VerificationCase::mangeney, 30, 20, 1, 100},
                                   {"Savage-Hutter cap", VerificationCase::parabolic_cap, 35, 25, 1, 125, false},
                                   {"Savage-Hutter cap, default film regularisation", VerificationCase::parabolic_cap, 35, 25, 1, 125},
                                   {"relaxation vs CVODE", VerificationCase::uniform_relaxation, 20, 0, 1, 50},
                                   {"bore reflection", VerificationCase::bore_reflection, 0, 0, 1, 100}};
  std::printf("\n### %s\n\n| case | n | error | CPU s | order |\n|---|---|---|---|---|\n", panel.title.c_str());
  for (const Case& c : cases) {
    VerificationConfig v;
    v.kind = c.kind;
    v.theta = c.theta_deg * deg;
    v.delta = c.delta_deg * deg;
    v.k = c.k;
    if (!c.regularised) {
      v.h_thin = 0.0;
      v.h_dry = 1e-12;
    }
    v.cells.clear();
    for (int l = 0; l < (quick ? 3 : 5); ++l) v.cells.push_back(c.coarsest << l);
    const VerificationResult r = verification_run(v);
    panel.curves.push_back({c.label, {}});
    double prev = 0;
    for (const VerificationLevel& l : r.levels) {
      panel.curves.back().second.push_back({l.cells, l.error, l.cpu_seconds});
      char order[32] = "";
      if (prev > 0) std::snprintf(order, sizeof order, "%.2f", std::log2(prev / l.error));
      std::printf("| %s | %zu | %.3e | %.4f | %s |\n", c.label, l.cells, l.error, l.cpu_seconds, order);
      prev = l.error;
    }
  }
  return panel;
}

// ---- work-precision D: Stoker wet dam break against Clawpack -------------------------------------------
/// Clawpack 5 classic 1D (HLLE Riemann solver, MC limiter, CFL 0.9, gfortran -O2, one core, this machine
/// class): unnormalised L1(h) at t = 0.5 s and CPU s, as given in issue 20.
struct PeerPoint {
  std::size_t cells;
  double error, cpu;
};
const std::vector<PeerPoint> clawpack_stoker = {{1000, 1.08e-2, 0.018}, {10000, 1.12e-3, 1.7}, {100000, 1.30e-4, 225.0}};

/// CPU s at which the curve (error falling with CPU s over the ladder) reaches `error`, log-log interpolated
/// between the two levels that bracket it; NaN outside the ladder.
double cpu_at_error(const std::vector<Point>& curve, double error) {
  for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
    const Point &a = curve[k], &b = curve[k + 1];
    if (a.error >= error && error >= b.error) {
      const double w = std::log(error / a.error) / std::log(b.error / a.error);
      return std::exp(std::log(a.cpu) + w * std::log(b.cpu / a.cpu));
    }
  }
  return NAN;
}

/// The stoker verification case (the code of `wallforce verify examples/verify_stoker.toml`) per variant;
/// small grids are timed as the best of several runs (the machine is shared; the best is the least disturbed).
Panel stoker(bool quick) {
  Panel panel{"D: Stoker wet dam break h 3 / 1 m, t = 0.5 s, [-5, 5] m, against Clawpack classic (HLLE, MC, CFL 0.9)",
              "L1(h) = sum |h - hbar| dx (m^2)", {}};
  struct Row {
    Variant v;
    std::size_t finest;
  };
  const std::size_t big = quick ? 4000 : 100000;
  const std::vector<Row> rows = {
      {{FluxKind::hll, Limiter::minmod}, std::size_t{quick ? 2000u : 16000u}},
      {{FluxKind::hll, Limiter::van_leer, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9}, big},  // verify_stoker's
      {{FluxKind::hll, Limiter::mc, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9}, big}};
  const std::vector<std::size_t> ladder = {250, 500, 1000, 2000, 4000, 8000, 16000, 32000, 64000, 100000};
  std::printf("\n### %s\n\n| variant | n | L1(h) m^2 | CPU s | order |\n|---|---|---|---|---|\n", panel.title.c_str());
  for (const Row& row : rows) {
    panel.curves.push_back({row.v.label(), {}});
    double prev = 0.0;
    std::size_t prev_n = 0;
    for (std::size_t n : ladder) {
      if (n > row.finest) break;
      VerificationConfig v;
      v.kind = VerificationCase::stoker;
      SolverConfig probe;
      apply(row.v, probe);
      v.numerics = probe.numerics;
      v.cells = {n};
      double cpu = 1e30, error = 0.0;
      for (int rep = 0; rep < (n <= 20000 ? 3 : 1); ++rep) {
        const VerificationResult r = verification_run(v);
        cpu = std::min(cpu, r.levels.back().cpu_seconds);
        error = r.levels.back().error;
      }
      panel.curves.back().second.push_back({n, error, cpu});
      char order[32] = "";
      if (prev > 0) std::snprintf(order, sizeof order, "%.2f", std::log(prev / error) / std::log(double(n) / double(prev_n)));
      std::printf("| %s | %zu | %.3e | %.4f | %s |\n", row.v.label().c_str(), n, error, cpu, order);
      std::fflush(stdout);
      prev = error;
      prev_n = n;
    }
  }
  for (const PeerPoint& c : clawpack_stoker)
    std::printf("| Clawpack classic 1D, HLLE / MC / CFL 0.9 (issue 20) | %zu | %.3e | %.4f | |\n", c.cells, c.error, c.cpu);
  std::vector<Point> peer;
  for (const PeerPoint& c : clawpack_stoker) peer.push_back({c.cells, c.error, c.cpu});
  std::printf("\nCPU time to Clawpack's error (log-log interpolation along each ladder; blank: outside it)\n\n"
              "| variant | Clawpack cells | Clawpack L1(h) | Clawpack CPU s | our CPU s at that L1(h) | ours / Clawpack |\n"
              "|---|---|---|---|---|---|\n");
  for (const auto& [label, curve] : panel.curves)
    for (const PeerPoint& c : clawpack_stoker) {
      const double t = cpu_at_error(curve, c.error);
      if (std::isnan(t)) std::printf("| %s | %zu | %.3e | %.4g | | |\n", label.c_str(), c.cells, c.error, c.cpu);
      else std::printf("| %s | %zu | %.3e | %.4g | %.4g | %.2f |\n", label.c_str(), c.cells, c.error, c.cpu, t, t / c.cpu);
    }
  panel.curves.push_back({"Clawpack classic 1D, HLLE / MC / CFL 0.9 (issue 20)", peer});
  return panel;
}

/// The panels as one log-log PNG through gnuplot (pngcairo), data inline in the script.
void work_precision_png(const std::vector<Panel>& panels, const std::string& png) {
  const std::string script_path = png + ".gp";
  std::FILE* f = std::fopen(script_path.c_str(), "w");
  if (!f) { std::fprintf(stderr, "cannot write %s\n", script_path.c_str()); return; }
  // The name from --png goes into a single-quoted gnuplot string (quotes doubled, control characters
  // refused) and never through a shell (issue 18: text in gnuplot scripts must not run commands).
  std::string quoted;
  for (char ch : png) {
    if (static_cast<unsigned char>(ch) < 0x20) { std::fprintf(stderr, "--png: control character in the name\n"); std::fclose(f); return; }
    quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
  }
  std::fprintf(f, "set terminal pngcairo size 1500,1500 font ',10'\nset output '%s'\n", quoted.c_str());
  std::fprintf(f, "set multiplot layout 2,2 title 'shallow solver: error against CPU time over refinement ladders (shallow\\_benchmark --png)'\n");
  std::fprintf(f, "set logscale xy\nset format x '10^{%%L}'\nset format y '10^{%%L}'\nset grid\nset key bottom left font ',8'\n");
  for (const Panel& p : panels) {
    std::fprintf(f, "set title '%s' noenhanced\nset xlabel 'CPU s (one core)'\nset ylabel '%s'\nplot \\\n", p.title.c_str(),
                 p.y_label.c_str());
    for (std::size_t k = 0; k < p.curves.size(); ++k)
      std::fprintf(f, "  '-' using 1:2 with linespoints lw 1.5 pt %zu title '%s' noenhanced%s\n", k % 12 + 1,
                   p.curves[k].first.c_str(), k + 1 < p.curves.size() ? ", \\" : "");
    for (const auto& [label, points] : p.curves) {
      for (const Point& q : points) std::fprintf(f, "%.6e %.6e\n", std::max(q.cpu, 1e-5), q.error);
      std::fprintf(f, "e\n");
    }
  }
  std::fprintf(f, "unset multiplot\n");
  std::fclose(f);
  pid_t pid = 0;
  const char* argv[] = {"gnuplot", script_path.c_str(), nullptr};
  int status = 1;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char* const*>(argv), environ) == 0)
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::fprintf(stderr, "gnuplot failed on %s\n", script_path.c_str());
  else std::remove(script_path.c_str());
}

// ---- steady path -------------------------------------------------------------------------------------
void steady_path() {
  const FrictionModel f;
  const double theta = 20 * deg, h_u = 0.02;
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  const double u = velocity_from_inertial_number(I, h_u, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 0.6, 300};
  c.left = {BoundaryKind::inflow, h_u, h_u * u};
  ObstacleConfig o;
  o.height = h_u;
  o.x_wall = 0.6;
  obstacle_apply(o, c);
  const double L = *dead_zone_length(o.height, theta, o.theta_min);
  const std::clock_t c0 = std::clock();
  Solver s(c, std::vector<double>(300, h_u), std::vector<double>(300, h_u * u));
  RunOptions ro;
  ro.t_end = 2.0;
  const RunResult r = s.run(ro);
  const double cpu_fv = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  WallForceParams wp;
  wp.x_section1 = 0.6 - L;
  const WallForce F_fv = wall_force_balance(c, s.depth(), s.discharge(), o, wp);
  SteadyProfileConfig pc;
  pc.model = c.model;
  pc.q = h_u * u;
  pc.h_start = h_u;
  pc.x_end = 0.6;
  pc.bed_x = {0.0, 0.6 - L, 0.6};
  pc.bed_b = {0.0, 0.0, o.height};
  for (std::size_t i = 0; i < 300; ++i) pc.x_out.push_back(c.grid.x_center(i));
  const int reps = 100;
  const std::clock_t c1 = std::clock();
  SteadyProfile p;
  for (int k = 0; k < reps; ++k) p = steady_profile_cvode(pc);
  const double cpu_ode = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC / reps;
  const WallForce F_ode = wall_force_balance(c, p.h, std::vector<double>(300, h_u * u), o, wp);
  std::printf("\n## Steady path over the dead zone (theta = 20 deg, h1 = H = 2 cm, 300 cells)\n\n");
  std::printf("| path | CPU s | F_n N/m | F_dyn | F_pressure | F_weight-friction |\n|---|---|---|---|---|---|\n");
  std::printf("| FV to t = 2 s (%zu steps) | %.4f | %.3f | %.3f | %.3f | %.3f |\n", r.steps, cpu_fv, F_fv.total,
              F_fv.dynamic, F_fv.pressure, F_fv.weight_friction);
  std::printf("| CVODE profile (%ld RHS evaluations) | %.6f | %.3f | %.3f | %.3f | %.3f |\n", p.rhs_evaluations,
              cpu_ode, F_ode.total, F_ode.dynamic, F_ode.pressure, F_ode.weight_friction);
}
}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string png;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--png") == 0 && i + 1 < argc) png = argv[++i];
  }
  if (argc > 1 && std::strcmp(argv[1], "--throughput") == 0) {
    throughput(false, 5);
    return 0;
  }
  if (argc > 1 && std::strcmp(argv[1], "--stoker") == 0) {
    stoker(quick);
    return 0;
  }
  throughput(quick);
  std::printf("\n## Work-precision\n");
  const std::vector<std::size_t> ladder_a = quick ? std::vector<std::size_t>{100, 200, 400}
                                                  : std::vector<std::size_t>{100, 200, 400, 800, 1600};
  std::vector<Variant> va = {{FluxKind::hll, Limiter::minmod},
                             {FluxKind::hll, Limiter::van_leer},
                             {FluxKind::hll, Limiter::mc},
                             {FluxKind::hll_einfeldt, Limiter::van_leer},
                             {FluxKind::hllc, Limiter::van_leer},
                             {FluxKind::rusanov, Limiter::van_leer},
                             {FluxKind::hll, Limiter::first_order},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk3},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9},
                             {FluxKind::hll, Limiter::mc, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9}};
  std::vector<Panel> panels;
  panels.push_back(table("A: Mangeney et al. (2000) dam break, theta = 30 deg, delta = 20 deg, t = 0.3 s", va, ladder_a, mangeney));

  const std::vector<std::size_t> ladder_b = quick ? std::vector<std::size_t>{50, 100, 200}
                                                  : std::vector<std::size_t>{50, 100, 200, 400, 800};
  const std::size_t n_ref = quick ? 800 : 3200;
  double cpu_ref = 0;
  const std::vector<double> ref = smooth({FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk3}, n_ref, &cpu_ref);
  auto smooth_point = [&](const Variant& v, std::size_t n) {
    double cpu = 0;
    const std::vector<double> h = smooth(v, n, &cpu);
    const std::size_t r = n_ref / n;
    double e = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double avg = 0;
      for (std::size_t k = 0; k < r; ++k) avg += ref[i * r + k] / static_cast<double>(r);
      e += std::abs(h[i] - avg);
    }
    return Point{n, e / static_cast<double>(n) / 0.02, cpu};
  };
  std::vector<Variant> vb = {{FluxKind::hll, Limiter::minmod},
                             {FluxKind::hll, Limiter::van_leer},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk2, Splitting::lie},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk3},
                             {FluxKind::hllc, Limiter::van_leer},
                             {FluxKind::rusanov, Limiter::van_leer},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk2, Splitting::strang, true},
                             {FluxKind::hll, Limiter::van_leer, TimeIntegrator::muscl_hancock, Splitting::strang, false, 0.9}};
  char title[200];
  std::snprintf(title, sizeof title,
                "B: smooth mu*(I) flow, periodic 20 deg incline, t = 0.3 s (reference: n = %zu, HLL / van Leer / SSP-RK3)",
                n_ref);
  panels.push_back(table(title, vb, ladder_b, smooth_point));
  panels.push_back(verification_cases(quick));
  panels.push_back(stoker(quick));
  steady_path();
  if (!png.empty()) work_precision_png(panels, png);
  return 0;
}
