// The shallow solver's scheme as scene keys, declared once beside NumericsConfig (solver.hpp): a new flux,
// limiter or integrator is one choice here and one case in solver.cpp's dispatch.
#include "shallow/solver.hpp"

namespace wallforce::shallow {

const ParameterTable<NumericsConfig>& numerics_parameters() {
  static const ParameterTable<NumericsConfig> table = [] {
    ParameterTable<NumericsConfig> t;
    t.choice("shallow.flux", [](auto& n) -> auto& { return n.flux; },
             std::vector<std::pair<std::string, FluxKind>>{{"hll", FluxKind::hll},
                                                          {"hll_einfeldt", FluxKind::hll_einfeldt},
                                                          {"hllc", FluxKind::hllc},
                                                          {"rusanov", FluxKind::rusanov}},
             "numerical flux")
        .choice("shallow.limiter", [](auto& n) -> auto& { return n.limiter; },
                std::vector<std::pair<std::string, Limiter>>{{"first_order", Limiter::first_order},
                                                            {"minmod", Limiter::minmod},
                                                            {"van_leer", Limiter::van_leer},
                                                            {"mc", Limiter::mc}},
                "MUSCL slope limiter")
        .choice("shallow.integrator", [](auto& n) -> auto& { return n.integrator; },
                std::vector<std::pair<std::string, TimeIntegrator>>{{"ssp_rk2", TimeIntegrator::ssp_rk2},
                                                                   {"ssp_rk3", TimeIntegrator::ssp_rk3},
                                                                   {"muscl_hancock", TimeIntegrator::muscl_hancock}},
                "time integrator of the hyperbolic part: SSP Runge-Kutta stages, or the one-stage MUSCL-Hancock "
                "predictor-corrector (docs/shallow.md)")
        .choice("shallow.splitting", [](auto& n) -> auto& { return n.splitting; },
                std::vector<std::pair<std::string, Splitting>>{{"strang", Splitting::strang}, {"lie", Splitting::lie}},
                "splitting of the gravity-friction source step")
        .real("shallow.cfl", "1", [](auto& n) -> auto& { return n.cfl; }, Range::left_open(0.0, 1.0),
              "target Courant number: at most 0.5 with ssp_rk2 and ssp_rk3, 1 with muscl_hancock (0.9 is its "
              "usual choice)");
    return t;
  }();
  return table;
}

}  // namespace wallforce::shallow
