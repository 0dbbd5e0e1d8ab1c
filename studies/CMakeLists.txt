# The study driver: parameters, scenes, outputs (summary.json, results.h5, tables, VTK) and the
# rbc-study command. The library is what the tests link.
# The code's version for every result's provenance (studies/harness/provenance.h), taken at every build.
set(rbc_version_header ${PROJECT_BINARY_DIR}/generated/rbc_code_version.h)
add_custom_target(rbc_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUTPUT=${rbc_version_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${rbc_version_header}
  COMMENT "The code's version for the results' provenance")

# The harness (the command line, parameters, checks, outputs, checkpoints, progress, rank sweeps,
# the registry, verify), the scenes and their runs, and the studies by subject, one file each.
add_library(rbc_studies
  harness/parameters.cc harness/provenance.cc harness/check.cc harness/output_directory.cc
  harness/hdf5_file.cc harness/memory.cc harness/checkpoint.cc harness/rank_sweep.cc harness/vtk_snapshot.cc harness/table.cc
  harness/progress.cc harness/plots.cc harness/probe_points.cc harness/verify.cc harness/study_registry.cc
  scenes/sph_numerics.cc scenes/startup_scene.cc scenes/channel_parameters.cc scenes/cell_scene.cc
  scenes/cell_run.cc scenes/throat_passage.cc scenes/contraction_flow_scene.cc scenes/capsule_run.cc
  scenes/cell_placement.cc scenes/suspension_scene.cc scenes/suspension_run.cc
  startup_flows/startup_convergence.cc startup_flows/startup_reference.cc startup_flows/startup_comparison.cc
  channels/channel_reference.cc
  red_cell/parachute.cc red_cell/parachute_sweep.cc red_cell/contraction.cc
  red_cell/stiffness_screen.cc
  blood/blood_laws.cc blood/steady_suspension.cc blood/suspension.cc blood/apparent_viscosity.cc
  comparisons/contraction_flow.cc comparisons/capsule_reference.cc comparisons/cell_shape.cc
  comparisons/work_precision.cc
  cost/bench.cc
  reliability/stability_map.cc reliability/long_run.cc)
target_include_directories(rbc_studies PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${HDF5_C_INCLUDE_DIRS} ${PROJECT_BINARY_DIR}/generated)
add_dependencies(rbc_studies rbc_code_version)
target_compile_definitions(rbc_studies PRIVATE RBC_POSTPROCESS_DIR="${PROJECT_SOURCE_DIR}/postprocess")
target_link_libraries(rbc_studies
  PUBLIC rbc_sph rbc_coupling rbc_coupling_fem rbc_reference_series rbc_reference_fem
  PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C ${VTK_LIBRARIES} nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)

add_executable(rbc-study harness/main.cc)
target_link_libraries(rbc-study PRIVATE rbc_studies OpenMP::OpenMP_CXX)
rbc_use_deal_ii(rbc-study)
