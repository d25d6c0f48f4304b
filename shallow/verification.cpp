// Verification cases: set-up, run and error measure of each; see verification.hpp.
#include "shallow/verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "core/inertial_number.hpp"
#include "calib/rheology_law.hpp"
#include "shallow/reference_solutions.hpp"
#include "shallow/scene.hpp"
#include "shallow/steady_profile_cvode.hpp"

namespace wallforce::shallow {

const std::vector<std::pair<const char*, VerificationCase>>& verification_case_names() {
  static const std::vector<std::pair<const char*, VerificationCase>> names = {
      {"ritter", VerificationCase::ritter},
      {"stoker", VerificationCase::stoker},
      {"mangeney", VerificationCase::mangeney},
      {"parabolic_cap", VerificationCase::parabolic_cap},
      {"uniform_flow", VerificationCase::uniform_flow},
      {"uniform_relaxation", VerificationCase::uniform_relaxation},
      {"pile_at_rest", VerificationCase::pile_at_rest},
      {"pile_sliding", VerificationCase::pile_sliding},
      {"bore_reflection", VerificationCase::bore_reflection},
      {"avalanche_impact", VerificationCase::avalanche_impact},
      {"steady_vs_fv", VerificationCase::steady_vs_fv},
  };
  return names;
}

namespace {

double or_default(double v, double d) { return v > 0.0 ? v : d; }

/// One level: the error, the figures (kept from the finest level) and the solver's CPU time.
struct Level {
  double error = 0.0;
  double cpu_seconds = 0.0;
  double mass_error = 0.0;
  std::vector<std::pair<std::string, double>> figures;
  std::vector<std::pair<double, double>> history;
};

struct Timed {
  RunResult run;
  double cpu_seconds;
};

Timed run_timed(Solver& s, double t_end) {
  RunOptions o;
  o.t_end = t_end;
  const std::clock_t start = std::clock();
  Timed t{s.run(o), 0.0};
  t.cpu_seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return t;
}

SolverConfig base(const VerificationConfig& v, double x_left, double length, std::size_t n) {
  SolverConfig c;
  c.model.theta = v.theta;
  c.model.k = v.k;
  c.model.beta = 1.0;   // the similarity references are for beta = 1; cases that allow beta set it
  c.model.h_beta = 0.0;
  if (v.h_thin >= 0.0) c.model.h_thin = v.h_thin;
  if (v.h_dry > 0.0) c.model.h_dry = v.h_dry;
  c.numerics = v.numerics;
  c.grid = {x_left, length, n};
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  return c;
}

void use_coulomb(SolverConfig& c, double delta) {
  if (delta > 0.0) {
    c.friction.kind = FrictionKind::coulomb;
    c.friction.mu_coulomb = std::tan(delta);
  } else {
    c.friction.kind = FrictionKind::none;
  }
}

/// Cell averages of a step h0 on x < x0 (exact wherever the dam falls).
std::vector<double> dam(const Grid& g, double x0, double h0) {
  std::vector<double> h(g.n);
  for (std::size_t i = 0; i < g.n; ++i) h[i] = h0 * std::clamp((x0 - g.x_face(i)) / g.dx(), 0.0, 1.0);
  return h;
}

/// The fixed domain of a case whose reference holds on an infinite one, and the run length.
struct Domain {
  double x_left, length, t_end;
  double x_right() const { return x_left + length; }
};

Domain dam_break_domain(const VerificationConfig& v, bool inclined) {
  return inclined ? Domain{-1.5, 3.9, or_default(v.t_end, 0.3)} : Domain{-1.0, 2.4, or_default(v.t_end, 0.15)};
}
Domain stoker_domain(const VerificationConfig& v) { return {-5.0, 10.0, or_default(v.t_end, 0.5)}; }
Domain parabolic_cap_domain(const VerificationConfig& v) { return {-1.5, 3.5, or_default(v.t_end, 0.5)}; }
Domain bore_reflection_domain(const VerificationConfig& v) { return {0.0, 2.0, or_default(v.t_end, 0.6)}; }

// the case defaults that both a run and its domain check (wave_extent) need
double dam_break_h0(const VerificationConfig& v) { return or_default(v.h0, 1.0); }
double bore_h0(const VerificationConfig& v) { return or_default(v.h0, 0.05); }
double bore_u0(const VerificationConfig& v) { return or_default(v.u0, 1.0); }
double stoker_h_left(const VerificationConfig& v) { return or_default(v.h0, 3.0); }
double stoker_h_right(const VerificationConfig& v) { return or_default(v.h_right, 1.0); }
double parabolic_cap_h0(const VerificationConfig& v) { return or_default(v.h0, 0.05); }
constexpr double parabolic_cap_L0 = 1.0;

/// Ritter (delta = 0, horizontal or not: m = g' tan(theta) is then Mangeney's acceleration) and
/// Mangeney et al. (2000): L1(h) / (h0 length) at t_end.
Level dam_break(const VerificationConfig& v, std::size_t n, bool inclined) {
  const double h0 = dam_break_h0(v);
  const Domain d = dam_break_domain(v, inclined);
  const double t_end = d.t_end, length = d.length;
  SolverConfig c = base(v, d.x_left, length, n);
  use_coulomb(c, inclined ? v.delta : 0.0);
  Solver s(c, dam(c.grid, 0.0, h0), std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, t_end);
  const double kg = v.k * c.model.g_cos();
  const double m = c.model.g_cos() * (std::tan(v.theta) - std::tan(inclined ? v.delta : 0.0));
  const auto h = s.depth();
  Level l;
  for (std::size_t i = 0; i < n; ++i)
    l.error += std::abs(h[i] - reference::mangeney(c.grid.x_center(i), t_end, 0.0, h0, kg, m).h) * c.grid.dx();
  l.error /= h0 * length;
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"h_min", *std::min_element(h.begin(), h.end())}, {"h_max_over_h0", *std::max_element(h.begin(), h.end()) / h0}};
  return l;
}

/// Stoker (1957): Sum |h_i - hbar_i| dx over the domain against the exact cell averages hbar_i, not
/// normalised, so that it reads like the peer codes' figures for the same case (docs/shallow.md).
Level stoker(const VerificationConfig& v, std::size_t n) {
  if (v.theta != 0.0) throw std::invalid_argument("stoker: the exact solution is for a horizontal bed (slope.theta_deg = 0)");
  const Domain d = stoker_domain(v);
  SolverConfig c = base(v, d.x_left, d.length, n);
  use_coulomb(c, 0.0);
  const double hl = stoker_h_left(v), hr = stoker_h_right(v);
  std::vector<double> h0 = dam(c.grid, 0.0, hl - hr);
  for (double& hi : h0) hi += hr;
  Solver s(c, h0, std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, d.t_end);
  const reference::StokerDamBreak exact = reference::stoker_dam_break(hl, hr, v.k * c.model.g_cos());
  const auto h = s.depth();
  const double dx = c.grid.dx();
  Level l;
  for (std::size_t i = 0; i < n; ++i)
    l.error += std::abs(h[i] - reference::stoker_cell_average(exact, c.grid.x_face(i), c.grid.x_face(i) + dx, d.t_end, 0.0)) * dx;
  // the shock: the last crossing of the mean of the middle and right depths, against s t
  const double mid = 0.5 * (exact.h_mid + hr);
  double x_shock = NAN;
  for (std::size_t i = n - 1; i > 0; --i)
    if (h[i - 1] >= mid && h[i] < mid) {
      x_shock = c.grid.x_center(i - 1) + (h[i - 1] - mid) / (h[i - 1] - h[i]) * dx;
      break;
    }
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"h_mid_exact_m", exact.h_mid},
               {"h_max_over_h0", *std::max_element(h.begin(), h.end()) / hl},
               {"shock_position_error_over_dx", (x_shock - exact.shock_speed * d.t_end) / dx}};
  return l;
}

Level parabolic_cap(const VerificationConfig& v, std::size_t n) {
  const Domain d = parabolic_cap_domain(v);
  const double H0 = parabolic_cap_h0(v), L0 = parabolic_cap_L0, t_end = d.t_end;
  SolverConfig c = base(v, d.x_left, d.length, n);
  use_coulomb(c, v.delta);
  std::vector<double> h(n);
  auto prim = [&](double x) {  // antiderivative of the parabola: exact cell averages
    const double s = std::clamp(x / L0, -1.0, 1.0);
    return H0 * L0 * (s - s * s * s / 3.0);
  };
  for (std::size_t i = 0; i < n; ++i) h[i] = (prim(c.grid.x_face(i) + c.grid.dx()) - prim(c.grid.x_face(i))) / c.grid.dx();
  const double kg = v.k * c.model.g_cos(), m = c.model.g_cos() * (std::tan(v.theta) - std::tan(v.delta));
  if (!(m > 2.0 * kg * H0 / L0))
    throw std::invalid_argument("parabolic_cap: the similarity solution needs g'(tan(theta) - tan(delta)) > 2 k g' H0 / L0");
  Solver s(c, h, std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, t_end);
  const double L = reference::parabolic_cap_half_length(L0, H0, kg, t_end).first;
  const double H = H0 * L0 / L, xc = 0.5 * m * t_end * t_end;
  const auto hn = s.depth();
  Level l;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = (c.grid.x_center(i) - xc) / L;
    l.error += std::abs(hn[i] - (std::abs(xi) < 1.0 ? H * (1.0 - xi * xi) : 0.0)) * c.grid.dx();
  }
  l.error /= H0 * L0;
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"half_length_m", L}};
  return l;
}

/// Uniform flow of the paper's mu*(I) law (Eq. 3 defaults) at the slope: (h_u, q_u).
std::pair<double, double> uniform_state(const SolverConfig& c, double h) {
  const auto I = calib::uniform_flow_inertial_number(c.model.theta, c.friction.law);
  if (!I) throw std::invalid_argument("uniform flow: no steady uniform mu*(I) flow at this slope");
  return {h, h * velocity_from_inertial_number(*I, h, c.friction.grain_diameter, c.model.g_cos(), c.friction.inertial)};
}

Level uniform_flow(const VerificationConfig& v, std::size_t n) {
  SolverConfig c = base(v, 0.0, 1.0, n);
  c.model.beta = v.beta;
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  const auto [hu, qu] = uniform_state(c, or_default(v.h0, 0.02));
  Solver s(c, std::vector<double>(n, hu), std::vector<double>(n, qu));
  const Timed t = run_timed(s, or_default(v.t_end, 1.0));
  const auto h = s.depth(), q = s.discharge();
  Level l;
  for (std::size_t i = 0; i < n; ++i) l.error = std::max({l.error, std::abs(h[i] - hu) / hu, std::abs(q[i] - qu) / qu});
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  return l;
}

Level uniform_relaxation(const VerificationConfig& v, std::size_t n) {
  const double length = 2.0;
  SolverConfig c = base(v, 0.0, length, n);
  c.model.beta = v.beta;
  c.model.h_beta = 1e-3;
  const auto [hu, qu] = uniform_state(c, or_default(v.h0, 0.02));
  const double h_in = 1.3 * hu;
  c.left = {BoundaryKind::inflow, h_in, qu};
  Solver s(c, std::vector<double>(n, hu), std::vector<double>(n, qu));
  const Timed t = run_timed(s, or_default(v.t_end, 6.0));
  SteadyProfileConfig pc;
  pc.model = c.model;
  pc.friction = c.friction;
  pc.q = qu;
  pc.h_start = h_in;
  pc.x_start = 0.0;
  pc.x_end = length;
  for (std::size_t i = 0; i < n; ++i) pc.x_out.push_back(c.grid.x_center(i));
  const SteadyProfile p = steady_profile_cvode(pc);
  if (p.status != SteadyProfileStatus::complete) throw std::runtime_error("uniform_relaxation: CVODE profile incomplete");
  const auto h = s.depth();
  Level l;
  for (std::size_t i = 0; i < n; ++i) l.error += std::abs(h[i] - p.h[i]) / hu / static_cast<double>(n);
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"outlet_residual", std::abs(h[n - 1] - hu) / hu}};
  return l;
}

/// Trapezoidal pile (back face s_back, plateau H, front face s_front) as exact-enough cell averages.
std::vector<double> pile(const Grid& g, double H, double xa, double s_back, double xc, double s_front) {
  const double xb = xa + H / s_back, xd = xc + H / s_front;
  auto shape = [&](double x) {
    if (x < xa || x > xd) return 0.0;
    if (x < xb) return s_back * (x - xa);
    if (x < xc) return H;
    return s_front * (xd - x);
  };
  std::vector<double> h(g.n);
  for (std::size_t i = 0; i < g.n; ++i) {
    double s = 0;
    for (int k = 0; k < 64; ++k) s += shape(g.x_face(i) + (k + 0.5) / 64.0 * g.dx());
    h[i] = s / 64.0;
  }
  return h;
}

/// Pile below its friction angle: faces with k dh/dx within [tan(theta) - mu, tan(theta) + mu] stand.
/// Error: the largest change of h (relative to H) or of q over the run; the reference is exactly 0.
Level pile_at_rest(const VerificationConfig& v, std::size_t n) {
  SolverConfig c = base(v, 0.0, 1.0, n);
  use_coulomb(c, v.delta);
  const double H = or_default(v.h0, 0.02);
  const std::vector<double> h0 = pile(c.grid, H, 0.2, 0.4, 0.6, 0.1);
  Solver s(c, h0, std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, or_default(v.t_end, 0.5));
  const auto h = s.depth(), q = s.discharge();
  Level l;
  for (std::size_t i = 0; i < n; ++i) l.error = std::max({l.error, std::abs(h[i] - h0[i]) / H, std::abs(q[i])});
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  return l;
}

/// Block steeper than its friction angle: in the plateau's interior (no pressure gradient until the
/// edge waves arrive, at sqrt(k g' H) t from each edge) the velocity is m t. Error: the median plateau
/// velocity against m t (round-off: the split Coulomb step is exact and the flux difference vanishes in
/// the uniform interior; the largest error sits in the cells the edge waves are entering).
Level pile_sliding(const VerificationConfig& v, std::size_t n) {
  SolverConfig c = base(v, 0.0, 2.0, n);
  use_coulomb(c, v.delta);
  const double H = or_default(v.h0, 0.05), t_end = or_default(v.t_end, 0.2);
  const std::vector<double> h0 = pile(c.grid, H, 0.2, 1.0, 1.2, 1.0);
  Solver s(c, h0, std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, t_end);
  const double m = c.model.g_cos() * (std::tan(v.theta) - std::tan(v.delta));
  if (!(m > 0.0)) throw std::invalid_argument("pile_sliding: needs theta > delta");
  const double reach = std::sqrt(v.k * c.model.g_cos() * H) * t_end + 0.5 * m * t_end * t_end;
  const auto h = s.depth(), q = s.discharge();
  Level l;
  std::vector<double> u;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = c.grid.x_center(i);
    if (x - (0.2 + H / 1.0) < reach || 1.2 - x < reach) continue;  // edge waves and the sliding shift
    u.push_back(q[i] / h[i]);
  }
  const int cells = static_cast<int>(u.size());
  if (cells < 3) throw std::invalid_argument("pile_sliding: t_end too long, the edge waves reach the whole plateau");
  std::nth_element(u.begin(), u.begin() + cells / 2, u.end());
  l.error = std::abs(u[cells / 2] - m * t_end) / (m * t_end);
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"plateau_cells", cells}, {"velocity_exact_m_s", m * t_end}};
  return l;
}

/// Error: |h_wall - h1| / h1 with the bore depth h1 of the jump conditions.
Level bore_reflection(const VerificationConfig& v, std::size_t n) {
  const Domain d = bore_reflection_domain(v);
  const double h0 = bore_h0(v), u0 = bore_u0(v), t_end = d.t_end;
  SolverConfig c = base(v, d.x_left, d.length, n);
  c.model.beta = v.beta;
  c.friction.kind = FrictionKind::none;
  c.left = {BoundaryKind::inflow, h0, h0 * u0};
  c.right.kind = BoundaryKind::wall;
  Solver s(c, std::vector<double>(n, h0), std::vector<double>(n, h0 * u0));
  const Timed t = run_timed(s, t_end);
  const double kg = v.k * c.model.g_cos();
  const double h1 = reference::reflected_bore_depth(h0, u0, v.beta, kg);
  const double x_exact = d.x_right() - h0 * u0 / (h1 - h0) * t_end;
  const auto h = s.depth();
  std::size_t i = n - 1;
  while (i > 0 && h[i] > 0.5 * (h0 + h1)) --i;
  double face = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < t.run.wall_time.size(); ++k)
    if (t.run.wall_time[k] > 0.5 * t_end) { face += t.run.wall_force_right[k]; ++count; }
  face /= std::max(count, 1);
  Level l;
  l.error = std::abs(h[n - 1] - h1) / h1;
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  l.figures = {{"bore_depth_m", h[n - 1]},
               {"bore_depth_exact_m", h1},
               {"bore_position_error_over_dx", (c.grid.x_face(i + 1) - x_exact) / c.grid.dx()},
               {"wall_face_force_relative_error", face / (0.5 * kg * h1 * h1) - 1.0}};
  return l;
}

/// Frictionless block of depth h0 on [0.1, 0.5] m at rest, a reflective wall at x = 1 m (and at x = 0).
/// The external forces are the two wall pressures and gravity, so P(t) - P(0) = int (F_left - F_right)
/// dt + g sin(theta) M t. Error: the defect of that balance over g sin(theta) M t_end (or the inflow
/// momentum scale on a flat bed); not round-off, since the front regularisations (film damping below
/// h_thin, q = 0 below h_dry) remove a little momentum (AvalancheImpact tests: 3.7e-4 P0).
Level avalanche_impact(const VerificationConfig& v, std::size_t n) {
  const double h0 = or_default(v.h0, 0.03), t_end = or_default(v.t_end, 1.0);
  SolverConfig c = base(v, 0.0, 1.0, n);
  c.model.beta = v.beta;
  c.model.h_beta = 1e-3;
  c.friction.kind = FrictionKind::none;
  c.left.kind = c.right.kind = BoundaryKind::wall;
  std::vector<double> h(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double xl = c.grid.x_face(i);
    h[i] = h0 * std::max(0.0, std::min(xl + c.grid.dx(), 0.5) - std::max(xl, 0.1)) / c.grid.dx();
  }
  Solver s(c, h, std::vector<double>(n, 0.0));
  const Timed t = run_timed(s, t_end);
  const double M = t.run.mass_initial, gravity = c.model.g * std::sin(v.theta) * M * t_end;
  double impulse = 0.0, t_prev = 0.0, peak = 0.0, t_peak = 0.0, t_arrival = -1.0;
  Level l;
  const std::size_t stride = std::max<std::size_t>(1, t.run.wall_time.size() / 200);
  for (std::size_t k = 0; k < t.run.wall_time.size(); ++k) {
    const double tk = t.run.wall_time[k], f = t.run.wall_force_right[k];
    impulse += (tk - t_prev) * (t.run.wall_force_left[k] - f);
    t_prev = tk;
    if (f > peak) { peak = f; t_peak = tk; }
    if (k % stride == 0 || k + 1 == t.run.wall_time.size()) l.history.push_back({tk, f});
  }
  // arrival: the face force first exceeds that of a layer of 1 % of h0 at rest against the wall
  const double kg = v.k * c.model.g_cos(), h_a = 1e-2 * h0;
  for (std::size_t k = 0; k < t.run.wall_time.size() && t_arrival < 0.0; ++k)
    if (t.run.wall_force_right[k] > 0.5 * kg * h_a * h_a) t_arrival = t.run.wall_time[k];
  double P = 0.0;
  for (double qi : s.discharge()) P += qi * c.grid.dx();
  const double scale = gravity > 0.0 ? gravity : 0.5 * c.model.g * h0 * h0 * t_end;
  l.error = std::abs(P - impulse - gravity) / scale;
  l.cpu_seconds = t.cpu_seconds;
  l.mass_error = t.run.mass_error_max;
  // Mangeney et al. (2000) with delta = 0 (frictionless dam break on the slope, beta = 1) reaches the
  // depth h_a at the wall, 0.5 m from the front, when sqrt(9 k g' h_a) t = 2 c0 t - 0.5 + m t^2/2
  // (reference::mangeney); the reflected depth only exceeds the incident one, so the computed arrival
  // may be earlier by the time the fan takes to thicken, never later beyond the front's smearing.
  const double c0 = std::sqrt(kg * h0), m = c.model.g * std::sin(v.theta), b = 2.0 * c0 - 3.0 * std::sqrt(kg * h_a);
  const double t_front = m > 0.0 ? (-b + std::sqrt(b * b + 2.0 * m * 0.5)) / m : 0.5 / b;
  l.figures = {{"peak_face_force_m3_s2", peak}, {"peak_time_s", t_peak}, {"arrival_time_s", t_arrival},
               {"arrival_time_exact_s", t_front}, {"arrival_time_relative_error", t_arrival / t_front - 1.0}, {"final_face_force_m3_s2", t.run.wall_force_right.back()}};
  return l;
}

/// Dead-zone closure at the slope, inflow of uniform depth h0 (paper's Eq. 3 law): error = |Fn_FV -
/// Fn_steady| / Fn_steady; figures: the jump positions where the steady path places one.
Level steady_vs_fv(const VerificationConfig& v, std::size_t n) {
  SceneConfig sc;
  sc.model.theta = v.theta;
  sc.model.beta = v.beta;
  sc.model.k = v.k;
  sc.numerics = v.numerics;
  const double h = or_default(v.h0, 0.02);
  SolverConfig probe = base(v, 0.0, 1.0, 4);
  const auto [hu, qu] = uniform_state(probe, h);
  sc.upstream = {BoundaryKind::inflow, hu, qu};
  const auto L = dead_zone_length(h, v.theta, sc.friction.law.theta_min);
  if (!L) throw std::invalid_argument("steady_vs_fv: no dead zone at or below theta_min");
  sc.grid = {0.0, 3.0 * *L, n};
  sc.obstacle = ObstacleConfig{};
  sc.obstacle->height = h;
  sc.obstacle->x_wall = 3.0 * *L;
  sc.wall.x_section1 = 2.0 * *L;
  const double u = qu / hu;
  sc.t_end = or_default(v.t_end, 8.0 * 3.0 * *L / u);
  sc.output_interval = sc.t_end / 100;
  sc.average_from = 0.75 * sc.t_end;
  const SteadyPrediction p = scene_steady_profile(sc);
  const std::clock_t start = std::clock();
  const SceneResult r = scene_run(sc);
  Level l;
  l.cpu_seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  l.mass_error = r.run.mass_error_max;
  l.error = std::abs(r.mean_wall_force->total - p.force.total) / p.force.total;
  l.figures = {{"Fn_steady_N_m", p.force.total}, {"Fn_fv_N_m", r.mean_wall_force->total},
               {"jump", p.profile.regime == ProfileRegime::jump ? 1.0 : 0.0}};
  if (p.profile.regime == ProfileRegime::jump) {
    const double mid = 0.5 * (p.profile.h_jump_upstream + p.profile.h_jump_downstream);
    const auto& hf = r.run.snapshots.back().h;
    double x_fv = NAN;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (hf[i] < mid && hf[i + 1] >= mid) {
        x_fv = r.x[i] + (mid - hf[i]) / (hf[i + 1] - hf[i]) * (r.x[i + 1] - r.x[i]);
        break;
      }
    l.figures.push_back({"x_jump_steady_m", p.profile.x_jump});
    l.figures.push_back({"x_jump_fv_m", x_fv});
    l.figures.push_back({"jump_offset_over_dx", (x_fv - p.profile.x_jump) / sc.grid.dx()});
  }
  return l;
}

Level run_level(const VerificationConfig& v, std::size_t n) {
  switch (v.kind) {
    case VerificationCase::ritter: return dam_break(v, n, false);
    case VerificationCase::stoker: return stoker(v, n);
    case VerificationCase::mangeney: return dam_break(v, n, true);
    case VerificationCase::parabolic_cap: return parabolic_cap(v, n);
    case VerificationCase::uniform_flow: return uniform_flow(v, n);
    case VerificationCase::uniform_relaxation: return uniform_relaxation(v, n);
    case VerificationCase::pile_at_rest: return pile_at_rest(v, n);
    case VerificationCase::pile_sliding: return pile_sliding(v, n);
    case VerificationCase::bore_reflection: return bore_reflection(v, n);
    case VerificationCase::avalanche_impact: return avalanche_impact(v, n);
    case VerificationCase::steady_vs_fv: return steady_vs_fv(v, n);
  }
  throw std::invalid_argument("verification: unknown case");
}

const char* error_measure(VerificationCase k) {
  switch (k) {
    case VerificationCase::ritter:
    case VerificationCase::mangeney: return "L1(h) / (h0 length) against the exact dam-break solution";
    case VerificationCase::stoker: return "L1(h) = sum |h - hbar| dx (m^2, unnormalised) against the exact cell averages";
    case VerificationCase::parabolic_cap: return "L1(h) / (H0 L0) against the similarity solution";
    case VerificationCase::uniform_flow: return "max relative drift of h and q from the uniform state";
    case VerificationCase::uniform_relaxation: return "mean |h_FV - h_CVODE| / h_u";
    case VerificationCase::pile_at_rest: return "max |h - h0| / H and max |q| (m^2/s); exact: 0";
    case VerificationCase::pile_sliding: return "relative error of the median plateau velocity against m t";
    case VerificationCase::bore_reflection: return "|h_wall - h1| / h1, h1 from the jump conditions";
    case VerificationCase::avalanche_impact: return "|P - P0 - wall impulse - g sin(theta) M t| / (g sin(theta) M t)";
    case VerificationCase::steady_vs_fv: return "|Fn_FV - Fn_steady| / Fn_steady";
  }
  return "";
}

/// Where the exact solution's outermost waves are at time t (leftmost, rightmost), for the cases whose
/// reference holds on an infinite domain only; empty for the others (periodic, walled, steady, at rest, or
/// checked by the case itself: pile_sliding).
std::optional<std::pair<double, double>> wave_extent(const VerificationConfig& v, double t) {
  const double g_cos = ModelParams{}.g * std::cos(v.theta), kg = v.k * g_cos;
  switch (v.kind) {
    case VerificationCase::ritter:
    case VerificationCase::mangeney: {
      const double delta = v.kind == VerificationCase::mangeney ? v.delta : 0.0;
      const double m = g_cos * (std::tan(v.theta) - std::tan(delta)), c0 = std::sqrt(kg * dam_break_h0(v));
      return std::pair{-c0 * t + 0.5 * m * t * t, 2.0 * c0 * t + 0.5 * m * t * t};  // fan head, dry front
    }
    case VerificationCase::stoker: {
      const reference::StokerDamBreak e = reference::stoker_dam_break(stoker_h_left(v), stoker_h_right(v), kg);
      return std::pair{-e.c_left * t, e.shock_speed * t};
    }
    case VerificationCase::parabolic_cap: {
      const double m = g_cos * (std::tan(v.theta) - std::tan(v.delta));
      const double L = reference::parabolic_cap_half_length(parabolic_cap_L0, parabolic_cap_h0(v), kg, t).first;
      return std::pair{0.5 * m * t * t - L, 0.5 * m * t * t + L};
    }
    case VerificationCase::bore_reflection: {
      const double h0 = bore_h0(v), u0 = bore_u0(v);
      const double h1 = reference::reflected_bore_depth(h0, u0, v.beta, kg);
      const double x_right = bore_reflection_domain(v).x_right();
      return std::pair{x_right - h0 * u0 / (h1 - h0) * t, x_right};  // the bore walks up to the inflow
    }
    default: return std::nullopt;
  }
}

Domain domain_of(const VerificationConfig& v) {
  switch (v.kind) {
    case VerificationCase::stoker: return stoker_domain(v);
    case VerificationCase::parabolic_cap: return parabolic_cap_domain(v);
    case VerificationCase::bore_reflection: return bore_reflection_domain(v);
    default: return dam_break_domain(v, v.kind == VerificationCase::mangeney);
  }
}

}  // namespace

std::string verification_domain_refusal(const VerificationConfig& v) {
  const Domain d = domain_of(v);
  const auto inside = [&](double t) {
    const auto e = wave_extent(v, t);
    // the bore case's right end is its wall: the bore starts there
    return !e || (e->first > d.x_left && (v.kind == VerificationCase::bore_reflection || e->second < d.x_right()));
  };
  if (inside(d.t_end)) return "";
  double lo = 0.0, hi = d.t_end;  // the waves only spread: bisect for the last time they are inside
  for (int it = 0; it < 60; ++it) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  const auto e = wave_extent(v, d.t_end);
  char text[400];
  std::snprintf(text, sizeof text,
                "by t_end = %g s the exact solution's waves reach the ends of the case's domain [%g, %g] m "
                "(they span [%.4g, %.4g] m), where its infinite-domain reference no longer holds: set "
                "verification.t_end_s to at most %.4g s",
                d.t_end, d.x_left, d.x_right(), e->first, e->second, lo);
  for (const auto& [name, kind] : verification_case_names())
    if (kind == v.kind) return std::string(name) + ": " + text;
  return text;
}

VerificationResult verification_run(const VerificationConfig& v) {
  if (v.cells.empty() || !std::is_sorted(v.cells.begin(), v.cells.end()))
    throw std::invalid_argument("verification: the refinement ladder must be non-empty and increasing");
  if (const std::string why = verification_domain_refusal(v); !why.empty()) throw std::invalid_argument(why);
  VerificationResult out;
  for (const auto& [name, kind] : verification_case_names())
    if (kind == v.kind) out.name = name;
  out.error_measure = error_measure(v.kind);
  for (std::size_t n : v.cells) {
    Level l = run_level(v, n);
    out.levels.push_back({n, l.error, l.cpu_seconds, l.mass_error});
    out.figures = std::move(l.figures);
    out.wall_force_history = std::move(l.history);
  }
  const std::size_t m = out.levels.size();
  if (m >= 2 && out.levels[m - 1].error > 0.0 && out.levels[m - 2].error > 0.0)
    out.order = std::log(out.levels[m - 2].error / out.levels[m - 1].error) /
                std::log(static_cast<double>(out.levels[m - 1].cells) / static_cast<double>(out.levels[m - 2].cells));
  return out;
}

}  // namespace wallforce::shallow
