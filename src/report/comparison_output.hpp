#pragma once
// What a comparison sweep leaves on disk (<out>/comparison.h5 schema wallforce.comparison v1,
// comparison.csv, PNGs) and prints: Fn/F0 against I like Fig. 8b (DEM points with their confidence
// intervals, model curves with their bands), Fn against theta, and speed against error (each model's
// |Fn - Fn_DEM| / Fn_DEM against its wall time, log-log).
#include <filesystem>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "src/compare/comparison_sweep.hpp"
#include "src/report/gnuplot_figure.hpp"

namespace wallforce {

struct ComparisonFiles {
  std::filesystem::path h5, csv;
  std::vector<std::filesystem::path> figures;
  std::string figure_error;  // why no figures were drawn
};

std::vector<Figure> comparison_figures(const ComparisonSweep& sweep, const std::filesystem::path& folder,
                                       const std::string& title);
ComparisonFiles write_comparison_outputs(const ComparisonSweep& sweep, const std::filesystem::path& folder,
                                         const std::string& title, const Provenance& provenance);
std::string comparison_sweep_csv(const ComparisonSweep& sweep);
std::string comparison_sweep_json(const ComparisonSweep& sweep);

}  // namespace wallforce
