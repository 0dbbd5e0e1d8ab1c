// Study `work-precision` (docs/physics.md section 5): what each digit of accuracy costs. Every
// scheme choice of the SPH core (kernel, smoothing ratio, density form, viscosity form, wall model)
// at several resolutions on two flows with a trusted reference:
//   - poiseuille: the start-up Poiseuille flow against its series solution at one time (L2 of every
//     fluid particle's u, relative to U_max; the scene of poiseuille-convergence);
//   - contraction: the steady flow through the 15 -> 5 um contraction against deal.II (L2 of every
//     fluid particle's velocity vector, relative to the FE throat centreline velocity; the scene of
//     contraction-flow).
// A scheme is the scene's own defaults (`reference`) with some parameters changed, written
// NAME=VALUE[+NAME=VALUE...]. Error against wall time of the time stepping; the Pareto front
// (no other run both faster and more accurate) and, for each error level, the fastest run that
// reaches it. A scheme that goes unstable is a result, recorded with the check that stopped it.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/scenes/contraction_flow_scene.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/input_error.h"
#include "studies/harness/output_directory.h"
#include "studies/harness/progress.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"
#include "studies/harness/provenance.h"
#include "studies/harness/study.h"
#include "studies/harness/table.h"

namespace studies {

namespace {

enum class Flow { poiseuille, contraction };
std::string to_string(Flow f) { return f == Flow::poiseuille ? "poiseuille" : "contraction"; }

struct Scheme {
  std::string name;                                         // as given: "reference" or NAME=VALUE+...
  std::vector<std::pair<std::string, std::string>> changes;  // empty for the reference
};

struct Run {
  Flow flow;
  std::string scheme;
  long resolution = 0;  // particles across the channel (Poiseuille) or the throat (contraction)
  double spacing = 0.0;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double wall_time = 0.0;               // median over the repeats, s
  std::vector<double> wall_times;       // every repeat
  coupling::ErrorNorms errors;
  bool stable = true;
  std::string instability;  // the check that stopped it
};

std::vector<Scheme> parse_schemes(const ParameterSet& p) {
  std::vector<Scheme> schemes;
  for (const std::string& text : p.text_list("schemes")) {
    Scheme s{text, {}};
    if (text != "reference") {
      std::stringstream parts(text);
      std::string part;
      while (std::getline(parts, part, '+')) {
        const std::size_t equals = part.find('=');
        if (equals == std::string::npos || equals == 0 || equals + 1 == part.size())
          throw InputError("parameter 'schemes' = '" + p.text("schemes") + "': scheme '" + text + "': '" + part +
                           "' is not NAME=VALUE; allowed: 'reference' or NAME=VALUE[+NAME=VALUE...] of the scenes' "
                           "parameters (kernel, smoothing_ratio, density_form, viscosity_form, wall_model, ...)");
        s.changes.emplace_back(part.substr(0, equals), part.substr(equals + 1));
      }
    }
    for (const Scheme& other : schemes)
      if (other.name == text) throw InputError("parameter 'schemes': scheme '" + text + "' is repeated");
    schemes.push_back(s);
  }
  if (schemes.empty()) throw InputError("parameter 'schemes' = '" + p.text("schemes") + "': no scheme given");
  return schemes;
}

std::vector<Flow> parse_flows(const ParameterSet& p) {
  std::vector<Flow> flows;
  for (const std::string& name : p.text_list("flows")) {
    Flow f;
    if (name == "poiseuille") f = Flow::poiseuille;
    else if (name == "contraction") f = Flow::contraction;
    else
      throw InputError("parameter 'flows' = '" + p.text("flows") + "': '" + name +
                       "' is unknown; allowed: a comma-separated list of poiseuille, contraction");
    if (std::find(flows.begin(), flows.end(), f) != flows.end())
      throw InputError("parameter 'flows' = '" + p.text("flows") + "': '" + name + "' is repeated");
    flows.push_back(f);
  }
  if (flows.empty()) throw InputError("parameter 'flows' = '" + p.text("flows") + "': no flow given");
  return flows;
}

// What defines a flow and its reference (the series, the one FE solve): a scheme may not change it.
const std::vector<std::string> flow_parameters{"density",     "kinematic_viscosity", "body_force",   "channel_width",
                                               "period",      "wide_width",          "throat_width", "wide_length",
                                               "taper_length"};

// The flow's scene parameters with the scheme's changes; InputError naming the scheme otherwise.
ParameterSet scene_parameters(Flow flow, const Scheme& scheme) {
  ParameterSet p;
  if (flow == Flow::poiseuille) declare_startup_scene_parameters(p, StartupFlowKind::poiseuille);
  else declare_contraction_flow_scene_parameters(p);
  for (const auto& [name, value] : scheme.changes) {
    if (std::find(flow_parameters.begin(), flow_parameters.end(), name) != flow_parameters.end())
      throw InputError("parameter 'schemes': scheme '" + scheme.name + "' changes '" + name +
                       "', which defines the flow and its reference, not the scheme; allowed: the numerical "
                       "parameters (kernel, smoothing_ratio, density_form, viscosity_form, wall_model, sound_speed, "
                       "time_step_factor, viscous_integration, ...)");
    try {
      p.set(name, value);
    } catch (const InputError& e) {
      throw InputError("parameter 'schemes': scheme '" + scheme.name + "' on " + to_string(flow) + ": " + e.what());
    }
  }
  return p;
}

// Whether the scheme changes nothing of the flow's defaults (then it is the reference there).
bool same_as_reference(Flow flow, const Scheme& scheme) {
  if (scheme.changes.empty()) return true;
  ParameterSet defaults;
  if (flow == Flow::poiseuille) declare_startup_scene_parameters(defaults, StartupFlowKind::poiseuille);
  else declare_contraction_flow_scene_parameters(defaults);
  const ParameterSet changed = scene_parameters(flow, scheme);
  for (const auto& [name, value] : scheme.changes)
    if (changed.text(name) != defaults.text(name)) return false;
  return true;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The runs no other run beats in both wall time and error, fastest first.
std::vector<const Run*> pareto_front(const std::vector<const Run*>& runs) {
  std::vector<const Run*> sorted = runs;
  std::sort(sorted.begin(), sorted.end(), [](const Run* a, const Run* b) {
    return a->wall_time != b->wall_time ? a->wall_time < b->wall_time : a->errors.l2 < b->errors.l2;
  });
  std::vector<const Run*> front;
  for (const Run* r : sorted)
    if (front.empty() || r->errors.l2 < front.back()->errors.l2) front.push_back(r);
  return front;
}

// Error levels 1, 2, 5 x 10^k from the first at or above the front's largest error (what its
// fastest run reaches) down to the last at or above its smallest (what some run still reaches).
std::vector<double> error_levels(const std::vector<const Run*>& front) {
  std::vector<double> levels;
  if (front.empty()) return levels;
  const double largest = front.front()->errors.l2, smallest = front.back()->errors.l2;
  for (int e = int(std::ceil(std::log10(largest))) + 1; e >= int(std::floor(std::log10(smallest))); --e)
    for (double m : {5.0, 2.0, 1.0}) {
      const double level = m * std::pow(10.0, e - 1);
      if (level < smallest * (1.0 - 1e-12)) continue;
      if (level >= largest * (1.0 - 1e-12)) levels.assign(1, level);  // the lowest level above the largest
      else levels.push_back(level);
    }
  return levels;
}

// The physics work-precision checks: the reference scheme's errors, bound as in the studies of its
// flows (poiseuille-convergence, contraction-flow); the other schemes are what is measured, and time
// is reported, not checked.
const CheckDefinition& poiseuille_reference_check() {
  static const CheckDefinition check =
      startup_checks("the series solution (Morris, Fox & Zhu 1997, section 4.2), the reference scheme", 40, 20).l2;
  return check;
}

const CheckDefinition& contraction_reference_check() {
  static const CheckDefinition check = contraction_checks(10, 10).field;
  return check;
}

class WorkPrecisionStudy : public Study {
 public:
  std::string name() const override { return "work-precision"; }
  std::string summary() const override {
    return "every SPH scheme choice at several resolutions on Poiseuille and the contraction: error against wall "
           "time, the Pareto front, the fastest scheme for each error level";
  }

  void declare_parameters(ParameterSet& p, bool quick) const override {
    p.declare_text("flows", "poiseuille,contraction", "flows to measure, comma-separated: poiseuille, contraction");
    p.declare_text("schemes",
                   quick ? "reference,kernel=wendland_c2,wall_model=adami,wall_model=morris"
                         : "reference,kernel=cubic_spline,kernel=wendland_c2,kernel=wendland_c2+smoothing_ratio=1.3,"
                           "density_form=continuity,viscosity_form=strain_rate,wall_model=adami,wall_model=morris,"
                           "wall_model=dummy",
                   "schemes, comma-separated: 'reference' (each scene's defaults) or NAME=VALUE[+NAME=VALUE...] "
                   "changing the scene's parameters (a scheme equal to a scene's defaults runs once there)");
    p.declare_integer_list("poiseuille_resolutions", quick ? "10,20" : "10,20,40",
                           "Poiseuille: particles across the plates, one run each", 4, 100000);
    p.declare_real("poiseuille_time", quick ? "0.0225" : "0.225", "s",
                   "Poiseuille: the time of the comparison with the series (the run's end)", 0.0, false);
    p.declare_integer_list("contraction_resolutions", "5,10",
                           "contraction: particles across the 5 um throat, one run each", 2, 10000);
    p.declare_real("contraction_time", quick ? "3e-4" : "1e-3", "s",
                   "contraction: the time the flow runs from rest before the comparison with the steady FE flow", 0.0,
                   false);
    p.declare_integer("fem_refinements", quick ? "2" : "3",
                      "global refinements of the deal.II reference of the contraction (Q2/Q1, corner-graded)", 0, 8);
    p.declare_integer("repeats", "1", "runs of each point; the wall time is their median (errors are deterministic)", 1,
                      100);
    declare_check(p, poiseuille_reference_check(), quick);
    declare_check(p, contraction_reference_check(), quick);
  }

  void validate(const ParameterSet& p) const override {
    for (Flow flow : parse_flows(p))
      for (const Scheme& scheme : parse_schemes(p)) {
        const ParameterSet sp = scene_parameters(flow, scheme);
        for (long n : resolutions(p, flow)) {
          try {
            if (flow == Flow::poiseuille) {
              StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, int(n), sp);
              sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
            } else {
              ContractionFlowScene scene = make_contraction_flow_scene(sp.real("throat_width") / double(n), sp);
              sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
            }
          } catch (const std::exception& e) {
            throw InputError("parameter 'schemes': scheme '" + scheme.name + "' on " + to_string(flow) + " at " +
                             std::to_string(n) + " across: " + e.what());
          }
        }
      }
  }

  std::vector<Check> run(const ParameterSet& p, const RunContext& context) const override {
    OutputDirectory out(context.output_directory);
    const std::vector<Flow> flows = parse_flows(p);
    const std::vector<Scheme> schemes = parse_schemes(p);
    const int repeats = int(p.integer("repeats"));

    // The contraction's reference, solved once (it does not depend on the SPH scheme).
    std::unique_ptr<reference_fem::ChannelFlow> fem;
    double fem_velocity = 0.0;
    coupling::ChannelGeometry contraction_channel;
    if (std::find(flows.begin(), flows.end(), Flow::contraction) != flows.end()) {
      const ParameterSet sp = scene_parameters(Flow::contraction, schemes.front());
      contraction_channel = make_contraction_flow_scene(sp.real("throat_width") / 5.0, sp).channel;
      fem = std::make_unique<reference_fem::ChannelFlow>(
          contraction_flow_reference(contraction_channel, sp, 2, int(p.integer("fem_refinements")), 6));
      fem->run();
      fem_velocity = throat_centre_velocity(*fem, contraction_channel);
    }

    // What runs: every flow x scheme (a scheme equal to the flow's reference once) x resolution.
    struct Point {
      Flow flow;
      const Scheme* scheme;
      long resolution;
    };
    std::vector<Point> points;
    double total_work = 0.0;
    for (Flow flow : flows)
      for (const Scheme& scheme : schemes) {
        if (&scheme != &schemes.front() && same_as_reference(flow, scheme) &&
            std::any_of(schemes.begin(), schemes.end(), [&](const Scheme& s) { return s.name == "reference"; }))
          continue;
        for (long n : resolutions(p, flow)) {
          points.push_back({flow, &scheme, n});
          total_work += repeats * estimated_work(p, flow, scheme, n);
        }
      }
    Progress progress(total_work, name());

    std::vector<Run> runs;
    for (const Point& point : points) {
      Run run;
      run.flow = point.flow;
      run.scheme = point.scheme->name;
      run.resolution = point.resolution;
      const ParameterSet sp = scene_parameters(point.flow, *point.scheme);
      const std::string what = to_string(point.flow) + " " + run.scheme + " " + std::to_string(point.resolution);
      for (int k = 0; k < repeats && run.stable; ++k) {
        try {
          if (point.flow == Flow::poiseuille) {
            StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, int(point.resolution), sp);
            sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
            run.wall_times.push_back(step(simulation, p.real("poiseuille_time"), progress, what));
            run.errors = compare_with_series(simulation, scene).errors;
            run.spacing = scene.fill.spacing_y;
            run.particles = simulation.particles().size();
            run.steps = simulation.steps();
          } else {
            ContractionFlowScene scene = make_contraction_flow_scene(sp.real("throat_width") / double(point.resolution), sp);
            sph::Simulation simulation(scene.fill.particles, scene.physics, scene.fill.domain);
            run.wall_times.push_back(step(simulation, p.real("contraction_time"), progress, what));
            run.errors = compare_with_fem(simulation, *fem, fem_velocity).errors;
            run.spacing = scene.spacing;
            run.particles = simulation.particles().size();
            run.steps = simulation.steps();
          }
        } catch (const sph::InstabilityError& e) {
          run.stable = false;
          run.instability = e.what();
        }
      }
      if (run.stable) run.wall_time = median(run.wall_times);
      runs.push_back(std::move(run));
    }
    progress.finish();

    // The reference scheme at each flow's finest resolution.
    Verdict verdict(p, name());
    for (const Run& r : runs)
      if (r.scheme == "reference" && r.resolution == resolutions(p, r.flow).back()) {
        const std::string where = to_string(r.flow) + ", n = " + std::to_string(r.resolution);
        // An unstable reference holds no bound: its error is not a number.
        const double l2 = r.stable ? r.errors.l2 : std::nan("");
        verdict.add(r.flow == Flow::poiseuille ? poiseuille_reference_check() : contraction_reference_check(), where,
                    l2);
      }
    const std::vector<Check> checks = verdict.checks();

    nlohmann::json summary = summary_head(*this, p, context);
    summary["references"] = {
        {"poiseuille", "the start-up series (docs/physics.md section 2) at poiseuille_time; U_ref = U_max = F l^2 / (8 nu)"},
        {"contraction", "deal.II Q2/Q1 steady Navier-Stokes on the same channel; U_ref = its centreline velocity in "
                        "the middle of the throat"}};
    if (fem) summary["contraction_reference_unknowns"] = fem->statistics().unknowns;
    summary["error_definition"] = "L2 = sqrt(sum_i V_i |u_i - u_ref(x_i)|^2 / sum_i V_i) / U_ref over the fluid "
                                  "particles (Poiseuille: the u component, equal volumes)";
    Hdf5File h5 = results_file(out, *this, p, context);
    std::ostringstream printed;
    for (Flow flow : flows) {
      std::vector<const Run*> flow_runs, stable;
      for (const Run& r : runs)
        if (r.flow == flow) {
          flow_runs.push_back(&r);
          if (r.stable) stable.push_back(&r);
        }
      const std::vector<const Run*> front = pareto_front(stable);
      const Table all = runs_table(flow_runs, front), fastest = fastest_table(stable, front);
      out.write_table("runs_" + to_string(flow), all, name() + " on " + to_string(flow) + ": every run");
      out.write_table("fastest_" + to_string(flow), fastest,
                      name() + " on " + to_string(flow) + ": the fastest run reaching each error level");
      printed << to_string(flow) << ": every run (* on the Pareto front)\n" << all.text();
      for (const Run* r : flow_runs)
        if (!r->stable) printed << "  " << r->scheme << " at " << r->resolution << " across: " << r->instability << "\n";
      printed << "\n"
              << to_string(flow) << ": the fastest run reaching each error level\n" << fastest.text() << "\n";
      nlohmann::json& j = summary["flows"][to_string(flow)];
      for (const Run* r : flow_runs) {
        nlohmann::json e{{"scheme", r->scheme},        {"resolution", r->resolution}, {"spacing_m", r->spacing},
                         {"particles", r->particles},  {"steps", r->steps},           {"stable", r->stable},
                         {"wall_time_s", r->wall_time}, {"wall_times_s", r->wall_times}};
        if (r->stable) e["errors"] = {{"L2", r->errors.l2}, {"Linf", r->errors.linf}};
        else e["instability"] = r->instability;
        e["pareto"] = std::find(front.begin(), front.end(), r) != front.end();
        j["runs"].push_back(e);
      }
      j["pareto_front"] = nlohmann::json::array();
      for (const Run* r : front) j["pareto_front"].push_back({{"scheme", r->scheme}, {"resolution", r->resolution},
                                                               {"wall_time_s", r->wall_time}, {"L2", r->errors.l2}});
      for (double level : error_levels(front)) {
        const Run* r = fastest_reaching(stable, level);
        j["fastest_for_error_level"].push_back({{"L2_at_most", level}, {"scheme", r->scheme},
                                                {"resolution", r->resolution}, {"wall_time_s", r->wall_time},
                                                {"L2", r->errors.l2}});
      }
      // results.h5: one group per scheme, its runs over resolution.
      for (std::size_t s = 0; s < schemes.size(); ++s) {
        std::vector<double> resolution, wall_time, l2, linf;
        for (const Run* r : flow_runs)
          if (r->scheme == schemes[s].name) {
            resolution.push_back(double(r->resolution));
            wall_time.push_back(r->stable ? r->wall_time : std::nan(""));
            l2.push_back(r->stable ? r->errors.l2 : std::nan(""));
            linf.push_back(r->stable ? r->errors.linf : std::nan(""));
          }
        if (resolution.empty()) continue;
        const std::string g = to_string(flow) + "/s" + std::to_string(s);
        h5.attribute(g, "scheme", schemes[s].name);
        h5.write(g, "resolution", resolution);
        h5.write(g, "wall_time", wall_time);
        h5.write(g, "L2", l2);
        h5.write(g, "Linf", linf);
      }
    }
    write_checks(h5, checks);
    h5.close();
    summary["checks"] = checks_json(checks);
    out.write_text("summary.json", summary.dump(2) + "\n");
    write_checks(out, checks);
    std::cout << printed.str() << "results in " << out.root() << ": summary.json, results.h5, tables/\n";
    return checks;
  }

 private:
  static std::vector<long> resolutions(const ParameterSet& p, Flow flow) {
    return p.integer_list(flow == Flow::poiseuille ? "poiseuille_resolutions" : "contraction_resolutions");
  }

  static double estimated_work(const ParameterSet& p, Flow flow, const Scheme& scheme, long n) {
    const ParameterSet sp = scene_parameters(flow, scheme);
    if (flow == Flow::poiseuille) {
      StartupScene scene = make_startup_scene(StartupFlowKind::poiseuille, int(n), sp);
      const std::size_t size = scene.fill.particles.size();
      sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
      return double(size) * std::ceil(p.real("poiseuille_time") / s.next_time_step());
    }
    ContractionFlowScene scene = make_contraction_flow_scene(sp.real("throat_width") / double(n), sp);
    const std::size_t size = scene.fill.particles.size();
    sph::Simulation s(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
    return double(size) * std::ceil(p.real("contraction_time") / s.next_time_step());
  }

  // Steps to t_end; the wall time of the stepping alone.
  static double step(sph::Simulation& simulation, double t_end, Progress& progress, const std::string& what) {
    const auto start = std::chrono::steady_clock::now();
    simulation.advance_to(t_end, [&](const sph::Simulation& s) { progress.advance(double(s.particles().size()), what); });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  static const Run* fastest_reaching(const std::vector<const Run*>& runs, double level) {
    const Run* best = nullptr;
    for (const Run* r : runs)
      if (r->errors.l2 <= level && (!best || r->wall_time < best->wall_time)) best = r;
    return best;
  }

  static Table runs_table(const std::vector<const Run*>& runs, const std::vector<const Run*>& front) {
    Table table({"scheme", "n across", "particles", "steps", "wall time [s]", "L2/U_ref", "Linf/U_ref", "Pareto"});
    for (const Run* r : runs) {
      const bool on_front = std::find(front.begin(), front.end(), r) != front.end();
      if (r->stable)
        table.add_row({r->scheme, std::to_string(r->resolution), std::to_string(r->particles), std::to_string(r->steps),
                       Table::scientific(r->wall_time, 2), Table::scientific(r->errors.l2, 2),
                       Table::scientific(r->errors.linf, 2), on_front ? "*" : ""});
      else
        table.add_row({r->scheme, std::to_string(r->resolution), "-", "-", "-", "unstable", "unstable", ""});
    }
    return table;
  }

  static Table fastest_table(const std::vector<const Run*>& stable, const std::vector<const Run*>& front) {
    Table table({"L2/U_ref at most", "fastest scheme", "n across", "wall time [s]", "its L2/U_ref"});
    for (double level : error_levels(front)) {
      const Run* r = fastest_reaching(stable, level);
      table.add_row({Table::scientific(level, 0), r->scheme, std::to_string(r->resolution), Table::scientific(r->wall_time, 2),
                     Table::scientific(r->errors.l2, 2)});
    }
    return table;
  }
};

}  // namespace

std::unique_ptr<Study> make_work_precision_study() { return std::make_unique<WorkPrecisionStudy>(); }

}  // namespace studies
