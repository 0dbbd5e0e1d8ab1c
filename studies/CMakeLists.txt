# The study driver: parameters, scenes, outputs (summary.json, results.h5, tables, VTK) and the
# rbc-study command. The library is what the tests link.
# The code's version for every result's provenance (studies/provenance.h), taken at every build.
set(rbc_version_header ${PROJECT_BINARY_DIR}/generated/rbc_code_version.h)
add_custom_target(rbc_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUTPUT=${rbc_version_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${rbc_version_header}
  COMMENT "The code's version for the results' provenance")

add_library(rbc_studies
  parameters.cc
  provenance.cc
  check.cc
  output_directory.cc
  hdf5_file.cc
  checkpoint.cc
  rank_sweep.cc
  vtk_snapshot.cc
  table.cc
  progress.cc
  plots.cc
  sph_numerics.cc
  startup_scene.cc
  startup_convergence.cc
  startup_reference.cc
  startup_comparison.cc
  probe_points.cc
  channel_reference.cc
  channel_parameters.cc
  cell_scene.cc
  cell_run.cc
  parachute.cc
  parachute_sweep.cc
  contraction.cc
  contraction_flow_scene.cc
  contraction_flow.cc
  capsule_run.cc
  capsule_reference.cc
  cell_shape.cc
  work_precision.cc
  stability_map.cc
  long_run.cc
  bench.cc
  verify.cc
  study_registry.cc)
target_include_directories(rbc_studies PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${HDF5_C_INCLUDE_DIRS} ${PROJECT_BINARY_DIR}/generated)
add_dependencies(rbc_studies rbc_code_version)
target_compile_definitions(rbc_studies PRIVATE RBC_POSTPROCESS_DIR="${PROJECT_SOURCE_DIR}/postprocess")
target_link_libraries(rbc_studies
  PUBLIC rbc_sph rbc_coupling rbc_coupling_fem rbc_reference_series rbc_reference_fem
  PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C ${VTK_LIBRARIES} nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)

add_executable(rbc-study main.cc)
target_link_libraries(rbc-study PRIVATE rbc_studies OpenMP::OpenMP_CXX)
rbc_use_deal_ii(rbc-study)
