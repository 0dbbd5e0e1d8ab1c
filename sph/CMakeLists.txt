# The particle solver: depends on Eigen and OpenMP only (docs/architecture.md).
set(rbc_sph_sources
  kernels.cc
  particles.cc
  cell_list.cc
  neighbour_list.cc
  particle_order.cc
  work_partition.cc
  physics.cc
  simulation.cc
  time_integration.cc
  density.cc
  particle_regularity.cc
  wall_models.cc
  momentum.cc
  membrane_coupling.cc
  run_time_checks.cc
  implicit_viscosity.cc
  profiled_channel.cc
  channel_fill.cc
  contour.cc
  membrane.cc)
add_library(rbc_sph ${rbc_sph_sources})
target_include_directories(rbc_sph PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rbc_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# Installed as RbcSph::sph (find_package(RbcSph); the top-level CMakeLists.txt).
set_target_properties(rbc_sph PROPERTIES EXPORT_NAME sph)

# The same core with only the Poiseuille scene's policies compiled in (RBC_SPH_POLICIES_ONLY in
# step_policies.h): what the general core's cost for a fluid-only scene is measured against
# (tests/benchmarks/policy_cost.cc). Not linked by anything but that benchmark.
add_library(rbc_sph_poiseuille_policies ${rbc_sph_sources})
target_compile_definitions(rbc_sph_poiseuille_policies PRIVATE RBC_SPH_POLICIES_ONLY)
target_include_directories(rbc_sph_poiseuille_policies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_sph_poiseuille_policies PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# The SPH core's instruction set, RBC_SPH_MARCH (the top-level CMakeLists.txt).
foreach(core rbc_sph rbc_sph_poiseuille_policies)
  target_compile_options(${core} PRIVATE ${RBC_SPH_COMPILE_OPTIONS})
endforeach()
