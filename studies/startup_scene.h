// The scenes `couette` and `poiseuille` (thesis section 4.1, physics.md section 2): fluid between
// plates at y = 0 and y = l, periodic in x, started from rest at t = 0 by the upper plate (Couette)
// or a body force (Poiseuille); with the series solution that is their exact reference.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "coupling/channel_geometry.h"
#include "coupling/error_norms.h"
#include "checkpoint.h"
#include "hdf5_file.h"
#include "parameters.h"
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

// The comparisons of a run so far in a checkpoint's record (studies/checkpoint.h), and back: the
// errors and the exact values are computed again from the particles' (y, u), the same bits.
void add_to_record(RunRecord& record, const std::vector<ComparisonAtTime>& comparisons);
std::vector<ComparisonAtTime> comparisons_from_record(const RunRecord& record, const StartupScene& scene);

}  // namespace studies
