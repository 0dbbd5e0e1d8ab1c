// Study `stability-map`: where the solver breaks. On the Poiseuille start-up
// (docs/physics.md section 2) and on the quick parachute (thesis set, linear springs; docs/physics.md
// section 3), the time-step factor (the step over the smallest stability bound of docs/physics.md
// section 1) is swept against one more quantity at a time, every other parameter at the scene's
// defaults:
//   poiseuille  Mach number U_ref / c, Reynolds number U_ref l / nu (the body force changed at
//               fixed nu, c following U_ref at the base Mach number), resolution;
//   parachute   Mach number U_channel / c, spring constant k = E_s / l0 (N/m^2), Reynolds number
//               rho U_channel W / mu (the body force changed; c the scene's, set by the membrane's
//               stresses, or U / parachute_mach if larger), resolution (the particle spacing).
// Each point runs for the physical time of `steps` steps at the bound (so every time-step factor
// covers the same time) and is stable, or not and by which run-time check. The map is a table per
// sweep, results.h5, summary.json with the largest stable factor of every swept value, and a plot.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/cell_scene.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "studies/harness/rank_sweep.h"
#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

// The run-time check that stopped a run, short, from its message (sph/run_time_checks.cc).
std::string check_label(const std::string& message) {
  const std::vector<std::pair<std::string, std::string>> labels = {
      {"non-finite", "non-finite"},         {"above the limit", "speed"},
      {"deviates from", "density"},         {"outside the domain", "out of domain"},
      {"crosses itself", "membrane crossing"}, {"leaked", "leak"},
      {"conjugate gradients", "implicit viscosity"}, {"through a wall:", "through a wall"}};
  for (const auto& [part, label] : labels)
    if (message.find(part) != std::string::npos) return label;
  return "other";
}

const std::vector<std::string> check_codes = {"stable", "non-finite", "speed", "density", "out of domain",
                                              "membrane crossing", "leak", "implicit viscosity", "through a wall",
                                              "other"};
long check_code(const std::string& label) {
  for (std::size_t k = 0; k < check_codes.size(); ++k)
    if (check_codes[k] == label) return long(k);
  return long(check_codes.size() - 1);
}

// One scene at one point of a sweep, ready to run.
struct Scene {
  sph::Particles particles;
  sph::Physics physics;
  sph::Domain domain;
  sph::Membrane membrane;
  double mach = 0.0, reynolds = 0.0;  // of the scene as set up
};

struct Point {
  double value = 0.0, factor = 0.0;
  bool stable = true;
  std::string check = "stable", message;
  double end_time = 0.0, wall_time = 0.0;
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  double mach = 0.0, reynolds = 0.0;
  std::string bound;  // the smallest stability bound at the start: what the factor multiplies
};

// A point as JSON and back (the points are spread over MPI ranks: studies/harness/rank_sweep.h).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Point, value, factor, stable, check, message, end_time, wall_time, steps,
                                   particles, mach, reynolds, bound)

std::string binding_bound(const sph::TimeStepBounds& b) {
  const double smallest = b.smallest();
  if (b.acoustic == smallest) return "acoustic";
  if (b.viscous == smallest) return "viscous";
  if (b.acceleration == smallest) return "acceleration";
  return "membrane";
}

struct Sweep {
  std::string flow, axis, unit;
  std::vector<double> values, factors;
  std::vector<Point> points;  // values x factors, factor fastest
  // The largest factor of the list below which every factor is stable (0: none), per value.
  std::vector<double> largest_stable_factor() const {
    std::vector<double> largest(values.size(), 0.0);
    for (std::size_t v = 0; v < values.size(); ++v)
      for (std::size_t f = 0; f < factors.size() && points[v * factors.size() + f].stable; ++f)
        largest[v] = factors[f];
    return largest;
  }
};

const CheckDefinition stable_at_bound_check{
    "stable_at_bound", "largest stable time-step factor of each swept value (the cell model's regime: Re < 1)", "",
    BoundKind::at_least, "1", "1", "the stability bounds of docs/physics.md section 1 (Morris, Fox & Zhu 1997)",
    "the bounds are sufficient: every run at the bound (factor 1) must be stable; the parachute at Re >= 1, a "
    "hundred times the thesis's flow, breaks at any step (the membrane no longer keeps the plasma out) and is "
    "mapped, not checked"};
const CheckDefinition viscous_limit_check{
    "viscous_limit", "smallest unstable time-step factor where the viscous bound binds", "", BoundKind::at_most,
    "4", "4", "the explicit diffusion limit",
    "the explicit viscous step must break by 4 times Morris's 0.125 h^2/nu (0.5 h^2/nu, twice the five-point "
    "Laplacian's dx^2/(4 nu)); a map that finds no boundary there has a viscous term too weak"};

class StabilityMapStudy : public Study {
 public:
  std::string name() const override { return "stability-map"; }
  std::string summary() const override {
    return "where the solver breaks: time-step factor against Mach, Reynolds, resolution (Poiseuille, parachute) "
           "and spring constant (parachute); stable or the check that stopped it";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_text("flows", "poiseuille,parachute", "flows to map, comma-separated: poiseuille, parachute");
    p.declare_real_list("time_step_factors", quick ? "1,3,4" : "0.5,1,1.5,2,2.5,3,3.5,4", "",
                        "time step over the smallest stability bound (docs/physics.md section 1), <= 10", 0.0, false);
    p.declare_integer("steps", quick ? "1000" : "5000",
                      "each point runs for the time of this many steps at the bound (factor 1)", 10, 100000000);
    p.declare_real_list("mach_numbers", quick ? "0.01,0.3" : "0.01,0.03,0.1,0.3", "",
                        "Mach numbers U / c of the Mach sweeps (< 1)", 0.0, false);
    p.declare_real_list("reynolds_numbers", quick ? "0.01,100" : "0.01,0.1,1,10,100", "",
                        "Reynolds numbers of the Reynolds sweeps (Poiseuille: U_ref l / nu; parachute: rho U W / mu)",
                        0.0, false);
    p.declare_integer_list("resolutions", quick ? "10,20" : "10,20,40",
                           "particles across the plates, the Poiseuille resolution sweep", 4, 100000);
    p.declare_real_list("spring_constants", quick ? "0.1,1e5" : "0.1,10,1e3,1e5", "N/m^2",
                        "membrane spring constants k = E_s / l0 of the parachute sweep (thesis: 8e2 to 8e4)", 0.0,
                        false);
    p.declare_integer("poiseuille_resolution", quick ? "10" : "20",
                      "particles across of the Poiseuille Mach and Reynolds sweeps", 4, 100000);
    p.declare_real("poiseuille_mach", "0.1", "", "Mach number of the Poiseuille Reynolds and resolution sweeps",
                   0.0, false, 1.0, false);
    p.declare_real("parachute_mach", "0.1", "",
                   "largest Mach number of the parachute Reynolds sweep: c is the scene's (set by the membrane's "
                   "stresses) or U / parachute_mach, the larger",
                   0.0, false, 1.0, false);
    p.declare_real_list("parachute_spacings", quick ? "1e-6" : "0.5e-6,1e-6", "m",
                        "particle spacings of the parachute resolution sweep (each must divide the 10 um width)", 0.0,
                        false);
    declare_check(p, stable_at_bound_check, quick);
    declare_check(p, viscous_limit_check, quick);
  }

  void validate(const ParameterSet& p) const override {
    for (const std::string& flow : p.text_list("flows"))
      if (flow != "poiseuille" && flow != "parachute")
        throw InputError("parameter 'flows' names '" + flow + "'; allowed: poiseuille, parachute");
    if (p.text_list("flows").empty()) throw InputError("parameter 'flows' is empty; allowed: poiseuille, parachute");
    for (double f : p.real_list("time_step_factors"))
      if (f > 10.0)
        throw InputError("parameter 'time_step_factors' holds " + number(f) + "; allowed: 0 < factor <= 10");
    for (double m : p.real_list("mach_numbers"))
      if (m >= 1.0) throw InputError("parameter 'mach_numbers' holds " + number(m) + "; allowed: 0 < Ma < 1");
    (void)plan(p);  // every scene set up as the run will set it up: what it refuses is refused here
  }

  bool distributed() const override { return true; }  // the points over the ranks

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    std::vector<Planned> planned = plan(p);
    std::vector<double> work;
    for (const Planned& s : planned) work.push_back(s.work);
    // The points are independent runs: over MPI ranks, each rank runs its share.
    const RankSweep ranks(work, context);
    Progress progress(ranks.my_work(), progress_label(name(), context), context.rank == 0);
    const std::vector<nlohmann::json> points =
        ranks.run([&](std::size_t k) { return nlohmann::json(run_point(planned[k], p.integer("steps"), progress)); });
    progress.finish();
    if (context.rank != 0) return {};  // rank 0 writes the map
    std::vector<Sweep> sweeps;
    for (std::size_t k = 0; k < planned.size(); ++k) {
      const Planned& s = planned[k];
      if (sweeps.empty() || sweeps.back().flow != s.flow || sweeps.back().axis != s.axis)
        sweeps.push_back({s.flow, s.axis, s.unit, {}, p.real_list("time_step_factors"), {}});
      Sweep& sweep = sweeps.back();
      if (sweep.values.empty() || sweep.values.back() != s.value) sweep.values.push_back(s.value);
      sweep.points.push_back(points[k].get<Point>());
    }
    const std::vector<Check> checks = check_sweeps(p, sweeps);
    write_results(out, p, context, sweeps, checks);
    return checks;
  }

 private:
  struct Planned {
    std::string flow, axis, unit;
    double value = 0.0, factor = 0.0, work = 0.0;
    Scene scene;
    sph::TimeStepBounds bounds{};  // at the start: what the factor multiplies
  };

  static Scene poiseuille(int across, double mach, double reynolds) {
    ParameterSet s;
    declare_startup_scene_parameters(s, StartupFlowKind::poiseuille);
    const double l = s.real("channel_width"), nu = s.real("kinematic_viscosity");
    if (reynolds > 0.0) s.set("body_force", number(8.0 * reynolds * nu * nu / (l * l * l)));  // U = F l^2 / (8 nu)
    const double u = s.real("body_force") * l * l / (8.0 * nu);
    s.set("sound_speed", number(u / mach));
    StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, across, s);
    return {std::move(scene.fill.particles), scene.physics, scene.fill.domain, {}, mach, u * l / nu};
  }

  // The quick parachute (thesis set) with, where given (> 0), its Mach number, spring constant,
  // Reynolds number (at Mach `mach`) or spacing changed.
  struct ParachuteChange {
    double mach = 0.0, spring_constant = 0.0, reynolds = 0.0, spacing = 0.0;
  };
  static Scene parachute(const ParachuteChange& change) {
    ParameterSet s;
    declare_cell_scene_parameters(s, CellSceneKind::parachute, true);
    if (change.spacing > 0.0) s.set("spacing", number(change.spacing));
    CellScene base = make_cell_scene(CellSceneKind::parachute, "thesis", s);
    if (change.spring_constant > 0.0) {  // E_s = k l0, l0 the rest edge length
      const double l0 = base.membrane_modulus / base.spring_constant;
      s.set("thesis.membrane_modulus", number(change.spring_constant * l0));
    }
    double u = base.channel_velocity;
    if (change.reynolds > 0.0) {  // U and Re follow the body force
      const double scale = change.reynolds / base.groups.reynolds_number;
      s.set("thesis.body_force", number(s.real("thesis.body_force") * scale));
      u *= scale;
    }
    if (change.reynolds > 0.0 && change.mach > 0.0) {
      // The scene's sound speed is set by the membrane's stresses (rho c^2 well above E_s / R), not
      // by the flow: it stays, unless the flow at this Re needs a faster one for its Mach number.
      s.set("sound_speed", number(std::max(base.physics.sound_speed, u / change.mach)));
    } else if (change.mach > 0.0) {
      s.set("sound_speed", number(u / change.mach));
    }
    CellScene scene = make_cell_scene(CellSceneKind::parachute, "thesis", s);
    const double c = scene.physics.sound_speed;
    return {std::move(scene.fill.particles), scene.physics, scene.fill.domain, std::move(scene.membrane),
            scene.channel_velocity / c, scene.groups.reynolds_number};
  }

  static std::vector<Planned> plan(const ParameterSet& p) {
    std::vector<Planned> planned;
    const std::vector<double> factors = p.real_list("time_step_factors");
    const long steps = p.integer("steps");
    auto add = [&](const std::string& flow, const std::string& axis, const std::string& unit, double value,
                   const std::function<Scene()>& make) {
      // One scene per value, set up as its runs will be (what the solver refuses is refused here),
      // and its bounds at the start; each factor runs a copy.
      Scene scene;
      sph::TimeStepBounds bounds{};
      try {
        scene = make();
        bounds = sph::Simulation(scene.particles, scene.physics, scene.domain, scene.membrane).time_step_bounds_now();
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(e.what()) + " (" + flow + ", " + axis + " = " + number(value) + ")");
      }
      for (double factor : factors) {
        const double work = double(scene.particles.size()) * double(steps) / factor;
        planned.push_back({flow, axis, unit, value, factor, work, scene, bounds});
      }
    };
    for (const std::string& flow : p.text_list("flows")) {
      if (flow == "poiseuille") {
        const int across = int(p.integer("poiseuille_resolution"));
        const double mach = p.real("poiseuille_mach");
        for (double m : p.real_list("mach_numbers"))
          add(flow, "mach", "", m, [&] { return poiseuille(across, m, 0.0); });
        for (double re : p.real_list("reynolds_numbers"))
          add(flow, "reynolds", "", re, [&] { return poiseuille(across, mach, re); });
        for (long n : p.integer_list("resolutions"))
          add(flow, "resolution", "particles across", double(n), [&] { return poiseuille(int(n), mach, 0.0); });
      } else {
        for (double m : p.real_list("mach_numbers"))
          add(flow, "mach", "", m, [&] { return parachute({m, 0.0, 0.0, 0.0}); });
        for (double k : p.real_list("spring_constants"))
          add(flow, "spring_constant", "N/m^2", k, [&] { return parachute({0.0, k, 0.0, 0.0}); });
        for (double re : p.real_list("reynolds_numbers"))
          add(flow, "reynolds", "", re, [&] { return parachute({p.real("parachute_mach"), 0.0, re, 0.0}); });
        for (double dx : p.real_list("parachute_spacings"))
          add(flow, "spacing", "m", dx, [&] { return parachute({0.0, 0.0, 0.0, dx}); });
      }
    }
    return planned;
  }

  static Point run_point(Planned& s, long steps, Progress& progress) {
    Point point;
    point.value = s.value;
    point.factor = s.factor;
    point.mach = s.scene.mach;
    point.reynolds = s.scene.reynolds;
    point.bound = binding_bound(s.bounds);
    point.end_time = double(steps) * s.bounds.smallest();
    sph::Physics physics = s.scene.physics;
    physics.time_step_factor = s.factor;
    sph::Simulation simulation(std::move(s.scene.particles), physics, s.scene.domain, std::move(s.scene.membrane));
    point.particles = simulation.particles().size();
    const std::string what = s.flow + " " + s.axis + " = " + number(s.value) + ", factor " + number(s.factor);
    const auto start = std::chrono::steady_clock::now();
    try {
      simulation.advance_to(point.end_time,
                            [&](const sph::Simulation& sim) { progress.advance(double(sim.particles().size()), what); });
    } catch (const sph::InstabilityError& e) {
      point.stable = false;
      point.message = e.what();
      point.check = check_label(point.message);
      // The work the point did not do.
      progress.advance(std::max(0.0, s.work - double(point.particles) * double(simulation.steps())), what);
    }
    point.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    point.steps = simulation.steps();
    return point;
  }

  std::vector<Check> check_sweeps(const ParameterSet& p, const std::vector<Sweep>& sweeps) const {
    Verdict verdict(p, name());
    for (const Sweep& sweep : sweeps) {
      const std::vector<double> largest = sweep.largest_stable_factor();
      for (std::size_t v = 0; v < sweep.values.size(); ++v) {
        const std::string where = sweep.flow + ", " + sweep.axis + " = " + number(sweep.values[v]);
        const Point& first = sweep.points[v * sweep.factors.size()];
        if (!(sweep.flow == "parachute" && first.reynolds >= 1.0))
          verdict.add(stable_at_bound_check, where, largest[v]);
        if (first.bound == "viscous") {
          double smallest_unstable = INFINITY;
          for (std::size_t f = 0; f < sweep.factors.size(); ++f)
            if (!sweep.points[v * sweep.factors.size() + f].stable)
              smallest_unstable = std::min(smallest_unstable, sweep.factors[f]);
          verdict.add(viscous_limit_check, where, smallest_unstable);
        }
      }
    }
    return verdict.checks();
  }

  void write_results(const OutputDirectory& out, const ParameterSet& p, const RunContext& context,
                     const std::vector<Sweep>& sweeps, const std::vector<Check>& checks) const {
    Hdf5File h5 = results_file(out, *this, p, context);
    nlohmann::json summary = summary_head(*this, p, context);
    summary["reference"] = "none: stability only, by the run-time checks of the SPH core";
    summary["stability"] = "a point is stable when it runs its whole time without a run-time check failing "
                           "(non-finite value, speed above the limit, density off rho0 by the limit, a particle out "
                           "of the domain, a membrane crossing itself, a leak)";
    std::string legend;
    for (std::size_t k = 0; k < check_codes.size(); ++k) legend += (k ? ", " : "") + std::to_string(k) + " " + check_codes[k];
    std::ostringstream printed;
    for (const Sweep& sweep : sweeps) {
      const std::string group = sweep.flow + "/" + sweep.axis;
      std::vector<long> stable, code;
      std::vector<double> end_time, steps, mach, reynolds;
      for (const Point& point : sweep.points) {
        stable.push_back(point.stable ? 1 : 0);
        code.push_back(check_code(point.check));
        end_time.push_back(point.end_time);
        steps.push_back(double(point.steps));
        mach.push_back(point.mach);
        reynolds.push_back(point.reynolds);
      }
      h5.write(group, "values", sweep.values);
      h5.write(group, "time_step_factors", sweep.factors);
      h5.write(group, "stable", stable);  // values x factors, factor fastest
      h5.write(group, "check", code);
      h5.write(group, "end_time", end_time);
      h5.write(group, "steps", steps);
      h5.write(group, "mach", mach);
      h5.write(group, "reynolds", reynolds);
      h5.attribute(group, "check_codes", legend);
      h5.attribute(group, "unit", sweep.unit);

      std::vector<std::string> headers = {sweep.axis + (sweep.unit.empty() ? "" : " [" + sweep.unit + "]"), "Ma", "Re",
                                          "bound"};
      for (double f : sweep.factors) headers.push_back("x" + number(f));
      headers.push_back("largest stable");
      Table table(headers);
      const std::vector<double> largest = sweep.largest_stable_factor();
      nlohmann::json js;
      js["flow"] = sweep.flow;
      js["axis"] = sweep.axis;
      js["unit"] = sweep.unit;
      for (std::size_t v = 0; v < sweep.values.size(); ++v) {
        const Point& first = sweep.points[v * sweep.factors.size()];
        std::vector<std::string> row = {number(sweep.values[v]), Table::scientific(first.mach, 2),
                                        Table::scientific(first.reynolds, 2), first.bound};
        for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
          const Point& point = sweep.points[v * sweep.factors.size() + f];
          row.push_back(point.stable ? "ok" : point.check);
          js["points"].push_back({{"value", point.value}, {"time_step_factor", point.factor},
                                  {"stable", point.stable}, {"check", point.check}, {"message", point.message},
                                  {"steps", point.steps}, {"end_time_s", point.end_time},
                                  {"wall_time_s", point.wall_time}, {"mach", point.mach},
                                  {"reynolds", point.reynolds}, {"particles", point.particles},
                                  {"binding_bound", point.bound}});
        }
        row.push_back(largest[v] > 0.0 ? number(largest[v]) : "none");
        table.add_row(row);
        js["largest_stable_factor"].push_back({{"value", sweep.values[v]}, {"factor", largest[v]}});
      }
      summary["sweeps"].push_back(js);
      const std::string stem = sweep.flow + "_" + sweep.axis;
      out.write_table(stem, table,
                      "stability-map: " + sweep.flow + ", time-step factor against " + sweep.axis +
                          " (ok: stable; otherwise the check that stopped the run)");
      printed << sweep.flow << ", time-step factor against " << sweep.axis << ":\n" << table.text() << "\n";
    }
    write_checks(h5, checks);
    h5.close();
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    std::cout << printed.str() << "results in " << out.root() << ": summary.json, results.h5, tables/\n";
  }
};

}  // namespace

std::unique_ptr<Study> make_stability_map_study() { return std::make_unique<StabilityMapStudy>(); }

}  // namespace studies
