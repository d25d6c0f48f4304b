#include "src/report/cross_validation_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "src/report/bed_profile_figures.hpp"

namespace wallforce {
namespace {

const ModelAnswer* dem_of(const ModelComparison& c) {
  for (const ModelAnswer& a : c.answers)
    if (a.model == "dem" && !a.no_answer) return &a;
  return nullptr;
}

}  // namespace

ContributionVerdict contribution_verdict(const ModelAnswer& a, const ModelAnswer& d) {
  ContributionVerdict v;
  const double allowed = a.Fn_band.value_or(0.0) + d.Fn_band.value_or(0.0);
  v.departs = std::abs(a.Fn - d.Fn) > allowed;
  // Fn_model - Fn_dem = dF_dyn + dF_pressure + dF_weight-friction - R, R the DEM's own balance residual
  // (measured Fn minus the balance with its measured geometry): the part no closure of Eqs. 12-16 can give.
  const double residual = d.Fn - (d.F_dyn + d.F_pressure + d.F_weight_friction);
  const std::pair<const char*, double> terms[] = {{"F_dyn (Eq. 14)", a.F_dyn - d.F_dyn},
                                                  {"F_pressure (Eq. 15)", a.F_pressure - d.F_pressure},
                                                  {"F_weight-friction (Eq. 16)", a.F_weight_friction - d.F_weight_friction},
                                                  {"the balance itself (DEM residual)", -residual}};
  const auto largest = std::max_element(std::begin(terms), std::end(terms), [](const auto& x, const auto& y) {
    return std::abs(x.second) < std::abs(y.second);
  });
  v.responsible = largest->first;
  v.difference = largest->second;
  return v;
}

ValidationSet validation_set_from(const ComparisonSweep& sweep, const std::string& rheology, const std::string& dem_data) {
  ValidationSet set;
  set.rheology = rheology;
  set.dem_data = dem_data;
  for (const ModelSeries& s : series_by_model(sweep)) {
    if (s.model == "dem") continue;
    ModelValidation m;
    m.model = s.model;
    for (std::size_t i = 0; i < s.answers.size(); ++i)
      if (const ModelAnswer* d = dem_of(*s.slopes[i])) {
        const ModelAnswer& a = *s.answers[i];
        const double dem_part = d->Fn_band ? *d->Fn_band / d->Fn : 0.0, model_part = a.Fn_band ? *a.Fn_band / a.Fn : 0.0;
        m.points.push_back({s.slopes[i]->theta_deg, a.I, relative_difference(a, *d), a.wall_seconds,
                            std::hypot(dem_part, model_part)});
      }
    set.models.push_back(std::move(m));
  }
  return set;
}

namespace {

// One model's errors against the DEM over the slopes of a sweep where both answered.
struct ModelErrors {
  double sum = 0, worst = 0;
  std::size_t compared = 0, covered = 0;
  nlohmann::ordered_json slopes = nlohmann::ordered_json::array();
};

ModelErrors model_errors(const ComparisonSweep& sweep, const std::string& model, bool heldout) {
  ModelErrors m;
  for (const ModelSeries& s : series_by_model(sweep)) {
    if (s.model != model) continue;
    for (std::size_t i = 0; i < s.answers.size(); ++i) {
      const ModelAnswer& a = *s.answers[i];
      const ModelAnswer* d = dem_of(*s.slopes[i]);
      if (!d) continue;
      const double e = relative_difference(a, *d);
      m.sum += std::abs(e);
      m.worst = std::max(m.worst, std::abs(e));
      ++m.compared;
      m.covered += !contribution_verdict(a, *d).departs;
      m.slopes.push_back({{"theta_deg", s.slopes[i]->theta_deg}, {"Fn", a.Fn}, {"Fn_dem", d->Fn},
                          {"relative_error", e}, {"wall_seconds", a.wall_seconds}, {"heldout", heldout}});
    }
  }
  return m;
}

nlohmann::ordered_json mean_or_null(const ModelErrors& m) {
  return m.compared ? nlohmann::ordered_json(m.sum / static_cast<double>(m.compared)) : nlohmann::ordered_json();
}

std::vector<std::string> continuum_models(const ComparisonSweep& sweep) {
  std::vector<std::string> models;
  for (const ModelSeries& s : series_by_model(sweep))
    if (s.model != "dem") models.push_back(s.model);
  return models;
}

// Fn of every model beside the DEM's, slope by slope.
std::string fn_table(const ComparisonSweep& sweep, const std::vector<std::string>& models) {
  std::string md = "| theta (deg) | I (DEM) | DEM Fn (N/m) |";
  for (const std::string& m : models) md += " " + m + " Fn ± band | error |";
  md += "\n|---|---|---|";
  for (std::size_t k = 0; k < models.size(); ++k) md += "---|---|";
  md += "\n";
  for (const ModelComparison& c : sweep.slopes) {
    const ModelAnswer* d = dem_of(c);
    md += fmt::format("| {:g} | {} | {} |", c.theta_deg, d ? fmt::format("{:.3g}", d->I) : "-",
                      d ? fmt::format("{:.4g} ± {:.2g}", d->Fn, d->Fn_band.value_or(NAN)) : "no DEM");
    for (const std::string& m : models) {
      const ModelAnswer* a = nullptr;
      for (const ModelAnswer& x : c.answers)
        if (x.model == m) a = &x;
      if (!a || a->no_answer) {
        md += " no answer | - |";
        continue;
      }
      md += fmt::format(" {:.4g}{} | {} |", a->Fn, a->Fn_band ? fmt::format(" ± {:.2g}", *a->Fn_band) : "",
                        d ? fmt::format("{:+.1f} %", 100 * relative_difference(*a, *d)) : "-");
    }
    md += "\n";
  }

  return md;
}

// Where each model's band misses the DEM, and why a band can: what it holds and what it does not.
std::string band_coverage_section(const ComparisonSweep& sweep, const ComparisonSweep& heldout,
                                  const std::vector<std::string>& models) {
  std::string md =
      "\n## Band coverage\n\nA continuum model's band is the 95 % propagation of the fitted uncertainties it consumes: "
      "the rheology's covariance, and for the analytic model the influence-zone laws' (src/compare/prediction_band.hpp). "
      "It holds no uncertainty of the model's form (the closure's geometry, the dead-zone obstacle, the toe impact, "
      "a depth-averaged jump), so where the form is what misses, the band does not cover the DEM; the term that "
      "differs most says where. The slopes where a model departs beyond the combined band (the DEM's and its own):\n\n";
  for (const std::string& m : models) {
    const ModelErrors fitted = model_errors(sweep, m, false), held = model_errors(heldout, m, true);
    std::string misses;
    for (const ComparisonSweep* s : {&sweep, &heldout})
      for (const ModelComparison& c : s->slopes) {
        const ModelAnswer* d = dem_of(c);
        if (!d) continue;
        for (const ModelAnswer& a : c.answers) {
          if (a.no_answer || a.model != m) continue;
          const ContributionVerdict v = contribution_verdict(a, *d);
          if (!v.departs) continue;
          misses += fmt::format("{}{:g}°{}: {:+.2g} N/m against ±{:.2g}, {} {:+.2g}", misses.empty() ? "" : "; ",
                                c.theta_deg, s == &heldout ? " (held out)" : "", a.Fn - d->Fn,
                                a.Fn_band.value_or(0.0) + d->Fn_band.value_or(0.0), v.responsible, v.difference);
        }
      }
    md += fmt::format("- {}: covers {} of {} slopes, {} of {} held out{}\n", m, fitted.covered, fitted.compared,
                      held.covered, held.compared, misses.empty() ? "" : "; misses " + misses);
  }
  return md;
}

}  // namespace

std::string cross_validation_json(const ComparisonSweep& sweep, const ComparisonSweep& heldout,
                                  const std::vector<std::string>& files) {
  nlohmann::ordered_json j;
  j["reference"] = "dem";
  j["models"] = nlohmann::ordered_json::object();
  for (const std::string& model : continuum_models(sweep)) {
    const ModelErrors fitted = model_errors(sweep, model, false), held = model_errors(heldout, model, true);
    nlohmann::ordered_json m;
    m["mean_abs_error"] = mean_or_null(fitted);
    m["max_abs_error"] = fitted.compared ? nlohmann::ordered_json(fitted.worst) : nlohmann::ordered_json();
    m["heldout_mean_abs_error"] = mean_or_null(held);
    m["heldout_max_abs_error"] = held.compared ? nlohmann::ordered_json(held.worst) : nlohmann::ordered_json();
    m["band_covers_dem"] = fitted.covered;
    m["slopes_compared"] = fitted.compared;
    m["heldout_band_covers_dem"] = held.covered;
    m["heldout_slopes_compared"] = held.compared;
    nlohmann::ordered_json slopes = fitted.slopes;
    for (const auto& x : held.slopes) slopes.push_back(x);
    m["slopes"] = slopes;
    j["models"][model] = m;
  }
  j["skipped"] = nlohmann::ordered_json::array();
  for (const ComparisonSweep* s : {&sweep, &heldout})
    for (const auto& [theta, reason] : s->skipped)
      j["skipped"].push_back({{"theta_deg", theta}, {"reason", reason}, {"heldout", s == &heldout}});
  j["files"] = files;
  return j.dump(2);
}

std::string cross_validation_markdown(const ComparisonSweep& sweep, const ComparisonSweep& heldout,
                                      const std::string& title, const std::string& command,
                                      const std::vector<std::string>& figures) {
  std::string md = "# Cross-validation: " + title + "\n\n";
  md += "Generated by\n\n```\n" + command + "\n```\n\n";
  md += "Every model sees the same incoming flow and rheology at each slope; the reference is our DEM wall scene "
        "(`wallforce dem wall`), read from its recorded data set. Bands are 95 %: the DEM's block-average confidence "
        "interval, and each continuum model's band propagated from the rheology fit covariance "
        "(src/compare/prediction_band.hpp) where it was computed. The DEM's contributions are its measured momentum "
        "budget from S1 in undisturbed flow to the wall (docs/dem_wall.md; a record without one: the control-volume "
        "balance, Eqs. 12-16, with the DEM's measured L, alpha, h2 and mu_zm); their sum differs from the measured Fn "
        "by the residual listed below. Each model's contributions are those of its own control volume, whose length "
        "and mass stand beside them, with the root-mean-square distance of its free surface from the DEM's over the "
        "DEM's control volume (a model's surface held at its inflow depth upstream of its own profile; the profiles "
        "are drawn below).\n\n";
  if (!sweep.slopes.empty()) md += "Incoming flow at the first slope: " + sweep.slopes.front().inflow + ".\n\n";

  const std::vector<std::string> models = continuum_models(sweep);
  md += "## Fn by slope\n\n" + fn_table(sweep, models);
  md += "\n## Contribution by contribution (model minus DEM, N/m)\n\n"
        "| model | theta (deg) | ΔF_dyn | ΔF_pressure | ΔF_weight-friction | CV length m (model / DEM) | "
        "CV mass kg/m (model / DEM) | surface rms mm | departs? | responsible | wall s |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ModelComparison& c : sweep.slopes) {
    const ModelAnswer* d = dem_of(c);
    if (!d) continue;
    for (const ModelAnswer& a : c.answers) {
      if (a.no_answer || a.model == "dem") continue;
      const ContributionVerdict v = contribution_verdict(a, *d);
      const auto pair = [](const std::optional<double>& m, const std::optional<double>& dem) {
        return fmt::format("{} / {}", m ? fmt::format("{:.3g}", *m) : "-", dem ? fmt::format("{:.3g}", *dem) : "-");
      };
      // the free surface against the DEM's over the DEM's control volume (bed_profile.hpp)
      const std::string surface = a.profile && d->profile && d->cv_length
                                      ? fmt::format("{:.2g}", 1e3 * surface_rms_difference(*a.profile, *d->profile,
                                                                                         -*d->cv_length))
                                      : "-";
      md += fmt::format("| {} | {:g} | {:+.3g} | {:+.3g} | {:+.3g} | {} | {} | {} | {} | {} | {:.3g} |\n", a.model,
                        c.theta_deg, a.F_dyn - d->F_dyn, a.F_pressure - d->F_pressure,
                        a.F_weight_friction - d->F_weight_friction, pair(a.cv_length, d->cv_length),
                        pair(a.cv_mass, d->cv_mass), surface, v.departs ? "yes" : "no",
                        v.departs ? v.responsible : "-", a.wall_seconds);
    }
  }
  md += "\nSummary: ";
  for (const std::string& m : models) {
    int departures = 0, compared = 0;
    std::vector<std::pair<std::string, int>> counts;
    for (const ModelComparison& c : sweep.slopes) {
      const ModelAnswer* d = dem_of(c);
      if (!d) continue;
      for (const ModelAnswer& a : c.answers) {
        if (a.no_answer || a.model != m) continue;
        ++compared;
        const ContributionVerdict v = contribution_verdict(a, *d);
        if (!v.departs) continue;
        ++departures;
        auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == v.responsible; });
        if (it == counts.end()) counts.emplace_back(v.responsible, 1); else ++it->second;
      }
    }
    std::string why;
    for (const auto& [name, n] : counts) why += fmt::format("{}{} ({})", why.empty() ? "" : ", ", name, n);
    md += fmt::format("{} departs from the DEM beyond the combined uncertainty at {} of {} slopes{}. ", m, departures,
                      compared, why.empty() ? "" : "; responsible: " + why);
  }
  md += "\n";
  md += band_coverage_section(sweep, heldout, models);
  md += "\n## DEM momentum budget residual\n\n"
        "Measured Fn minus the sum of the DEM's contributions: how well the DEM's own measured budget closes (a record "
        "without one: what the control-volume balance with the DEM's measured geometry cannot explain even with a "
        "perfect closure).\n\n| theta (deg) | Fn measured | balance | residual |\n|---|---|---|---|\n";
  for (const ModelComparison& c : sweep.slopes)
    if (const ModelAnswer* d = dem_of(c)) {
      const double balance = d->F_dyn + d->F_pressure + d->F_weight_friction;
      md += fmt::format("| {:g} | {:.4g} | {:.4g} | {:+.3g} ({:+.1f} %) |\n", c.theta_deg, d->Fn, balance, d->Fn - balance,
                        100 * (d->Fn - balance) / d->Fn);
    }

  if (!heldout.slopes.empty() || !heldout.skipped.empty()) {
    md += "\n## Held-out slopes\n\nSlopes of the held-out DEM data set (compare.dem_heldout): no fit (rheology, "
          "closure) has seen them, so the errors here say how each model does on cases it was not tuned on.\n\n";
    md += fn_table(heldout, models) + "\n| model | mean abs. error | max abs. error | slopes |\n|---|---|---|---|\n";
    for (const std::string& m : models) {
      const ModelErrors e = model_errors(heldout, m, true);
      md += e.compared ? fmt::format("| {} | {:.1f} % | {:.1f} % | {} |\n", m,
                                     100 * e.sum / static_cast<double>(e.compared), 100 * e.worst, e.compared)
                       : fmt::format("| {} | - | - | 0 |\n", m);
    }
    for (const auto& [theta, reason] : heldout.skipped) md += fmt::format("\n- {:g} deg: {}", theta, reason);
    md += "\n";
  }
  md += "\n## Speed against error\n\n| model | mean abs. error | max abs. error | median wall s | slopes |\n"
        "|---|---|---|---|---|\n";
  for (const ModelValidation& m : validation_set_from(sweep, "", "").models) {
    double sum = 0, worst = 0;
    for (const ValidationPoint& p : m.points) {
      sum += std::abs(p.relative_error);
      worst = std::max(worst, std::abs(p.relative_error));
    }
    md += m.points.empty() ? fmt::format("| {} | - | - | - | 0 |\n", m.model)
                           : fmt::format("| {} | {:.1f} % | {:.1f} % | {:.3g} | {} |\n", m.model,
                                         100 * sum / static_cast<double>(m.points.size()), 100 * worst,
                                         median_wall_seconds(m), m.points.size());
  }
  if (!sweep.skipped.empty()) {
    md += "\n## Slopes without any answer\n\n";
    for (const auto& [theta, reason] : sweep.skipped) md += fmt::format("- {:g} deg: {}\n", theta, reason);
  }
  std::vector<std::string> summary_figures, profile_rows;
  for (const std::string& f : figures) {
    const std::string name = std::filesystem::path(f).filename().string();
    const std::string surface_prefix = kSurfaceFigurePrefix;
    if (name.rfind(kFrictionFigurePrefix, 0) == 0) continue;  // listed beside its surface figure
    if (name.rfind(surface_prefix, 0) != 0) {
      summary_figures.push_back(f);
      continue;
    }
    const std::string slope = name.substr(surface_prefix.size(), name.size() - surface_prefix.size() - 4);
    const std::string friction = (std::filesystem::path(f).parent_path() / (kFrictionFigurePrefix + slope + ".png")).string();
    profile_rows.push_back(fmt::format("| {} | [free surface and dead zone]({}) | [basal friction]({}) |\n", slope, f, friction));
  }
  if (!summary_figures.empty()) {
    md += "\n## Figures\n\n";
    for (const std::string& f : summary_figures) md += "![" + f + "](" + f + ")\n\n";
  }
  if (!profile_rows.empty()) {
    md += "\n## Profiles along the bed\n\nPer slope, the DEM's time-averaged free surface, dead zone and basal friction "
          "(its /fields and /basal; of the first seed's run, in the channel its growth stopped at) against each model's: the steady and "
          "shallow paths' depth over their dead-zone bed, with their rheology's mu(I) of the local flow upstream of the dead "
          "zone and the closure's mu_zm on it (what their balance, Eq. 16, uses); the analytic model's control volume "
          "(Eq. 10). The dashed vertical line is the DEM budget's S1 (undisturbed flow).\n\n"
          "| theta (deg) | surface | basal friction |\n|---|---|---|\n";
    for (const std::string& row : profile_rows) md += row;
  }
  return md;
}

}  // namespace wallforce
