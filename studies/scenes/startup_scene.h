// The scenes `couette` and `poiseuille` (thesis section 4.1, docs/physics.md section 2): fluid between
// plates at y = 0 and y = l, periodic in x, started from rest at t = 0 by the upper plate (Couette)
// or a body force (Poiseuille); with the series solution that is their exact reference.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "coupling/channel_geometry.h"
#include "coupling/error_norms.h"
#include "studies/harness/check.h"
#include "studies/harness/checkpoint.h"
#include "studies/harness/hdf5_file.h"
#include "studies/harness/parameters.h"
#include "reference_fem/startup_flow.h"
#include "sph/channel_fill.h"
#include "sph/physics.h"
#include "sph/simulation.h"

namespace studies {

enum class StartupFlowKind { couette, poiseuille };

std::string to_string(StartupFlowKind);

// Declares the scene's parameters (with the thesis' values as defaults).
void declare_startup_scene_parameters(ParameterSet& parameters, StartupFlowKind kind);

struct StartupScene {
  StartupFlowKind kind;
  coupling::ChannelGeometry channel;
  sph::ChannelParticles fill;
  sph::Physics physics;
  std::unique_ptr<reference_fem::StartupFlow> exact;
  double lattice_number = 0.0;  // Re l / dx = U_ref l^2 / (nu dx), what equation_of_state = auto reads
};

// Throws InputError naming the parameter for combinations a single range cannot express (a period
// shorter than twice the support at this resolution, say).
StartupScene make_startup_scene(StartupFlowKind kind, int particles_across, const ParameterSet& parameters);

// The scene on a square period (channel_length set to channel_width) with about `particles`
// particles: n x n fluid particles, n = round(sqrt(particles)) and at least 8, plus the wall rows.
// What the benchmarks step (`rbc-study bench`'s channel, build/bin/sph-benchmarks).
StartupScene make_square_startup_scene(StartupFlowKind kind, std::size_t particles, ParameterSet parameters);

// Every fluid particle's u against the exact solution at its height above the lower plate.
struct ComparisonAtTime {
  double time = 0.0;
  coupling::ErrorNorms errors;
  std::vector<double> y, u_sph, u_exact;
};
ComparisonAtTime compare_with_series(const sph::Simulation& simulation, const StartupScene& scene);

// The comparisons of one run in results.h5: GROUP/tK/{y, u_sph, REFERENCE} with attribute time_s,
// and GROUP/{times, L2, Linf}; `reference` names the reference's dataset (u_exact, u_reference).
void write_comparisons(Hdf5File& h5, const std::string& group, const std::vector<ComparisonAtTime>& comparisons,
                       const std::string& reference);

// The comparisons of a run so far in a checkpoint's record (studies/harness/checkpoint.h), and back: the
// errors and the exact values are computed again from the particles' (y, u), the same bits.
void add_to_record(RunRecord& record, const std::vector<ComparisonAtTime>& comparisons);
std::vector<ComparisonAtTime> comparisons_from_record(const RunRecord& record, const StartupScene& scene);

}  // namespace studies

namespace studies {

// The checks of an SPH start-up ladder against its reference (the series, or the SUNDIALS-
// integrated solution): at the ladder's finest resolution L2 and Linf at every comparison time and
// L2 once the start is past; the observed order between successive resolutions. The bounds are the
// start-up acceptance at 40 particles across (L2 1% of U_ref, 0.3% once developed), stated for the
// finest resolution of the study's full and quick ladders by the first-order factor 40/n, the least a
// consistent scheme gives (the order check asks for the second): a ladder run coarser than its
// variant's is held to them and fails.
struct StartupChecks {
  CheckDefinition l2, l2_developed, linf, order;
};
StartupChecks startup_checks(const std::string& reference, int full_finest, int quick_finest);
void declare_startup_checks(ParameterSet& parameters, const StartupChecks& checks, bool quick);

// SUNDIALS against the series: the integrated start-up's largest difference from the series over
// the plates, relative to U_ref, at each comparison time.
extern const CheckDefinition sundials_against_series_check;

// One rung of a ladder: its resolution and its comparisons at the comparison times.
struct StartupRung {
  int resolution = 0;
  const std::vector<ComparisonAtTime>* comparisons = nullptr;
};
// Adds the checks of one ladder (the rungs in increasing resolution, the same comparison times);
// `label` names its case in each check's where ("" for none). The order is checked only
// `with_order`.
void check_startup_ladder(Verdict& verdict, const StartupChecks& checks, const std::string& label,
                          const std::vector<StartupRung>& ladder, double viscous_time, bool with_order);

}  // namespace studies
