#include "studies/harness/input_error.h"
#include "studies/harness/study.h"

namespace studies {

std::string Study::plot_script() const {
  std::string stem = name();
  for (char& c : stem)
    if (c == '-') c = '_';
  return "plot_" + stem + ".py";
}

const std::vector<std::unique_ptr<Study>>& all_studies() {
  static const std::vector<std::unique_ptr<Study>> studies = [] {
    std::vector<std::unique_ptr<Study>> list;
    list.push_back(make_poiseuille_convergence_study());
    list.push_back(make_couette_convergence_study());
    list.push_back(make_startup_reference_study());
    list.push_back(make_startup_comparison_study());
    list.push_back(make_fem_convergence_study());
    list.push_back(make_channel_reference_study());
    list.push_back(make_contraction_reference_study());
    list.push_back(make_parachute_study());
    list.push_back(make_parachute_stiffness_study());
    list.push_back(make_parachute_density_ratio_study());
    list.push_back(make_parachute_viscosity_ratio_study());
    list.push_back(make_contraction_study());
    list.push_back(make_stiffness_screen_study());
    list.push_back(make_suspension_study());
    list.push_back(make_apparent_viscosity_study());
    list.push_back(make_contraction_flow_study());
    list.push_back(make_capsule_reference_study());
    list.push_back(make_cell_shape_study());
    list.push_back(make_work_precision_study());
    list.push_back(make_stability_map_study());
    list.push_back(make_long_run_study());
    list.push_back(make_bench_study());
    list.push_back(make_verify_study());
    return list;
  }();
  return studies;
}

const Study& find_study(const std::string& name) {
  std::string known;
  for (const auto& study : all_studies()) {
    if (study->name() == name) return *study;
    known += (known.empty() ? "" : ", ") + study->name();
  }
  throw InputError("unknown study '" + name + "'; known studies: " + known);
}

}  // namespace studies
