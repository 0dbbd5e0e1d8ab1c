// Micro-benchmarks of the SPH step's passes (Google Benchmark): the neighbour search, the
// density passes, the force passes and whole steps, on the fluid-only channel at 1e3 ... 1e6
// particles (the Poiseuille scene at its defaults) and, for the force passes and steps, with
// implicit viscosity. Each counter
// is per second of wall time: particles (particle-passes) and, for the force passes, pairs.
//   build/bin/sph-benchmarks [--benchmark_filter=Force] [--benchmark_repetitions=5]
// Threads: OMP_NUM_THREADS (default: all cores).
#include <benchmark/benchmark.h>


#include "sph/simulation.h"
#include "studies/scenes/startup_scene.h"

namespace {

// The Poiseuille scene of the studies (studies/scenes/startup_scene.h, its defaults: 1 mm gap, water,
// c = 2.5e-4 m/s, F = 2e-4 m/s^2, quintic kernel, h = dx, Morris walls) on a square period, n x n
// fluid particles, n = sqrt(particles), with p = c^2 rho at every size; the same scene as
// `rbc-study bench`'s channel.
sph::Simulation channel(std::int64_t particles, sph::ViscousIntegration integration) {
  studies::ParameterSet p;
  studies::declare_startup_scene_parameters(p, studies::StartupFlowKind::poiseuille);
  p.set("equation_of_state", "absolute");
  p.set("viscous_integration", sph::to_string(integration));
  auto scene = studies::make_square_startup_scene(studies::StartupFlowKind::poiseuille, particles, p);
  return sph::Simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
}

void count(benchmark::State& state, const sph::Simulation& s, std::uint64_t pairs = 0) {
  state.counters["particles"] = benchmark::Counter(double(s.particles().size()), benchmark::Counter::kIsIterationInvariantRate);
  if (pairs > 0) state.counters["pairs"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
}

void NeighbourSearch(benchmark::State& state) {
  sph::Simulation s = channel(state.range(0), sph::ViscousIntegration::explicit_step);
  for (auto _ : state) s.run_neighbour_search();
  count(state, s);
}

void DensityPasses(benchmark::State& state) {
  sph::Simulation s = channel(state.range(0), sph::ViscousIntegration::explicit_step);
  for (auto _ : state) s.run_density_passes();
  count(state, s);
}

void ForcePasses(benchmark::State& state) {
  sph::Simulation s = channel(state.range(0), sph::ViscousIntegration::explicit_step);
  const std::uint64_t before = s.pair_interactions();
  for (auto _ : state) s.run_force_passes();
  count(state, s, s.pair_interactions() - before);
}

void ForcePassesImplicitViscosity(benchmark::State& state) {
  sph::Simulation s = channel(state.range(0), sph::ViscousIntegration::crank_nicolson);
  const std::uint64_t before = s.pair_interactions();
  for (auto _ : state) s.run_force_passes();
  count(state, s, s.pair_interactions() - before);
}

void Step(benchmark::State& state, sph::ViscousIntegration integration) {
  sph::Simulation s = channel(state.range(0), integration);
  const std::uint64_t before = s.pair_interactions();
  for (auto _ : state) s.advance_to(s.time() + s.next_time_step());
  count(state, s, s.pair_interactions() - before);
}

void StepExplicit(benchmark::State& state) { Step(state, sph::ViscousIntegration::explicit_step); }
void StepCrankNicolson(benchmark::State& state) { Step(state, sph::ViscousIntegration::crank_nicolson); }

BENCHMARK(NeighbourSearch)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(DensityPasses)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ForcePasses)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ForcePassesImplicitViscosity)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(StepExplicit)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(StepCrankNicolson)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
