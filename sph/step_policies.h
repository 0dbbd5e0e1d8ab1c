// The combinations of physics the step is compiled for (Simulation::choose_step_functions): each
// kernel with each viscous term and wall model, for one phase and for several. The passes defined
// in their own files (density.cc, particle_regularity.cc, wall_models.cc, momentum.cc) are
// instantiated for these lists. A build with RBC_SPH_POLICIES_ONLY (sph/CMakeLists.txt:
// rbc_sph_poiseuille_policies) holds the Poiseuille scene's policies alone, the quintic kernel,
// explicit Morris viscosity, Morris walls and one phase: what "skip what a scene doesn't need" is
// measured against (tests/benchmarks/policy_cost.cc).
//
// Each list is a macro that applies its argument to every entry (an explicit instantiation needs
// each combination spelled out).
#pragma once

#include "kernels.h"
#include "physics.h"

#ifdef RBC_SPH_POLICIES_ONLY
#define RBC_SPH_FOR_EACH_KERNEL(F, ...) F(QuinticSpline, __VA_ARGS__)
#define RBC_SPH_FOR_EACH_WALL(F, ...) F(WallModel::morris, __VA_ARGS__)
#define RBC_SPH_FOR_EACH_PHASES(F, ...) F(false, __VA_ARGS__)
// The viscous terms of the step's force passes, and none: the acoustic sub-steps' pair loop.
#define RBC_SPH_FOR_EACH_VISCOUS(F, ...) F(ViscousTerm::morris, __VA_ARGS__) F(ViscousTerm::none, __VA_ARGS__)
#else
#define RBC_SPH_FOR_EACH_KERNEL(F, ...) F(CubicSpline, __VA_ARGS__) F(QuinticSpline, __VA_ARGS__) F(WendlandC2, __VA_ARGS__)
#define RBC_SPH_FOR_EACH_WALL(F, ...) \
  F(WallModel::dummy, __VA_ARGS__) F(WallModel::morris, __VA_ARGS__) F(WallModel::adami, __VA_ARGS__)
#define RBC_SPH_FOR_EACH_PHASES(F, ...) F(false, __VA_ARGS__) F(true, __VA_ARGS__)
#define RBC_SPH_FOR_EACH_VISCOUS(F, ...)                                                       \
  F(ViscousTerm::morris, __VA_ARGS__) F(ViscousTerm::strain_rate, __VA_ARGS__)                  \
      F(ViscousTerm::implicit_morris, __VA_ARGS__) F(ViscousTerm::none, __VA_ARGS__)
#endif
