// "Skip what a scene doesn't need", measured: the fluid-only Poiseuille scene
// stepped by this program built twice from this one source, against the general SPH core
// (build/bin/sph-policy-cost-general: every kernel, viscosity form, wall model and phase count in
// its table) and against a core with only this scene's policies compiled in
// (build/bin/sph-policy-cost-only, RBC_SPH_POLICIES_ONLY). tests/benchmarks/compare_policy_builds.sh
// runs the two alternately and reports the medians and their ratio.
//   sph-policy-cost-{general,only} [PARTICLES_ACROSS [SECONDS]]   (threads: OMP_NUM_THREADS)
// Prints one line: particles, steps, seconds, particle-steps per second.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "poiseuille_square_scene.h"
#include "sph/simulation.h"

int main(int argc, char** argv) {
  const int across = argc > 1 ? std::atoi(argv[1]) : 100;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 3.0;
  if (across < 8 || !(seconds > 0.0)) {
    std::fprintf(stderr, "usage: %s [PARTICLES_ACROSS >= 8 [SECONDS > 0]]\n", argv[0]);
    return 2;
  }
  sph_benchmark::Scene scene = sph_benchmark::poiseuille_square_scene(across);
  sph::Simulation simulation(std::move(scene.fill.particles), scene.physics, scene.fill.domain);
  const double dt = simulation.next_time_step();
  simulation.advance_to(200 * dt);  // warm up: caches, the first neighbour searches
  const std::uint64_t start_steps = simulation.steps();
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    simulation.advance_to(simulation.time() + 100 * dt);
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double steps = double(simulation.steps() - start_steps), particles = double(simulation.particles().size());
  std::printf("%.0f %.0f %.3f %.6e\n", particles, steps, elapsed, particles * steps / elapsed);
  return 0;
}
