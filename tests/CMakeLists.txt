# One GoogleTest executable per module, mirroring the source folders; ctest runs them all.
include(GoogleTest)

# ctest runs two tests at once on two cores, each with two OpenMP threads. Threads that spin at a
# barrier while another process holds their core slow the barrier-heavy implicit viscosity of the
# cell studies tenfold and more (a quick contraction beside verify: 15 s alone, over 8 minutes);
# waiting passively they yield the core.
set(RBC_TEST_ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

function(rbc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${RBC_TEST_ENVIRONMENT})
endfunction()

rbc_test(test_sph
  SOURCES sph/test_kernels.cc sph/test_cell_list.cc sph/test_neighbour_list.cc sph/test_simulation.cc
          sph/test_contour.cc sph/test_membrane.cc sph/test_channel_fill.cc
          sph/test_implicit_viscosity.cc sph/test_simulation_state.cc sph/test_advection_step.cc
          sph/test_physics.cc sph/test_particle_order.cc sph/test_work_partition.cc sph/test_wall_models.cc
          sph/test_decaying_flows.cc sph/test_layered_channel.cc sph/test_cells.cc
  LIBRARIES rbc_sph)
rbc_test(test_reference_fem
  SOURCES reference_fem/test_startup_flow.cc reference_fem/test_startup_integration.cc
  LIBRARIES rbc_reference_series)
rbc_test(test_coupling
  SOURCES coupling/test_channel_geometry.cc coupling/test_error_norms.cc coupling/test_red_cell_shape.cc
          coupling/test_particle_interpolation.cc coupling/test_velocity_profile.cc coupling/test_shape_distance.cc
  LIBRARIES rbc_coupling)
rbc_test(test_studies
  SOURCES studies/harness/test_parameters.cc studies/harness/test_table.cc studies/harness/test_check.cc
          studies/harness/test_checkpoint.cc studies/harness/test_outputs.cc studies/harness/test_rbc_study.cc
          studies/harness/test_verify.cc studies/harness/test_verdicts.cc studies/harness/test_repository_text.cc
          studies/harness/test_rank_sweep.cc studies/harness/test_determinism.cc
          studies/harness/test_run_time_checks.cc studies/harness/test_faults.cc studies/harness/test_progress.cc
          studies/scenes/test_startup_scene.cc studies/scenes/test_cell_scene.cc studies/scenes/test_throat_passage.cc
          studies/scenes/test_cell_placement.cc studies/scenes/test_suspension_scene.cc
          studies/scenes/test_suspension_run.cc
          studies/startup_flows/test_startup_comparison.cc studies/startup_flows/test_scheme_choices.cc
          studies/startup_flows/test_reynolds_range.cc
          studies/channels/test_fem_studies.cc
          studies/red_cell/test_cell_studies.cc studies/red_cell/test_stiffness_screen.cc
          studies/blood/test_blood_laws.cc studies/blood/test_suspension.cc studies/blood/test_apparent_viscosity.cc
          studies/comparisons/test_contraction_flow.cc studies/comparisons/test_capsule_reference.cc
          studies/comparisons/test_cell_shape.cc studies/comparisons/test_work_precision.cc
          studies/cost/test_bench.cc
          studies/reliability/test_stability_map.cc studies/reliability/test_long_run.cc
  LIBRARIES rbc_studies)
# A full disk injected into a program (LD_PRELOAD) where a test may not mount a small tmpfs.
add_library(rbc_full_disk SHARED studies/harness/full_disk.c)
target_link_libraries(rbc_full_disk PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(test_studies rbc_full_disk)
target_compile_definitions(test_studies PRIVATE RBC_STUDY_EXECUTABLE="$<TARGET_FILE:rbc-study>"
                                               RBC_FULL_DISK_LIBRARY="$<TARGET_FILE:rbc_full_disk>"
                                               RBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_studies rbc-study)
target_link_libraries(test_studies PRIVATE nlohmann_json::nlohmann_json ${VTK_LIBRARIES} ${HDF5_C_LIBRARIES}
                      MPI::MPI_C)
target_include_directories(test_studies PRIVATE ${HDF5_C_INCLUDE_DIRS})

# The verdict: every study's quick variant, every check of every study must pass (exit code 0;
# 4 if a check fails). The longest test: it starts first.
add_test(NAME verify_every_check_passes
         COMMAND rbc-study run verify --output ${PROJECT_BINARY_DIR}/verify-results)
set_tests_properties(verify_every_check_passes PROPERTIES COST 100000 TIMEOUT 1800 FIXTURES_SETUP verify_results
                     ENVIRONMENT ${RBC_TEST_ENVIRONMENT})
# Its files read by the tools they are for: pdflatex compiles every LaTeX table, every Markdown
# table has its rule's cells, h5py reads results.h5's text as str, every VTK file has its TimeValue
# and is in a .pvd.
add_test(NAME verify_outputs_follow_their_formats
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/harness/check_output_formats.py
                 ${PROJECT_BINARY_DIR}/verify-results)
set_tests_properties(verify_outputs_follow_their_formats PROPERTIES FIXTURES_REQUIRED verify_results TIMEOUT 600)
# The Python reader (postprocess/rbc_results.py) gives back every group, dataset and attribute of
# those results.h5 files and every entry of their summary.json unchanged.
add_test(NAME postprocess_reader_reads_every_result
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/postprocess/test_rbc_results.py
                 ${PROJECT_BINARY_DIR}/verify-results)
set_tests_properties(postprocess_reader_reads_every_result PROPERTIES FIXTURES_REQUIRED verify_results TIMEOUT 600)

# The README's overview of the studies regenerated from some studies' results: their rows new,
# the others kept (postprocess/verification_tables.py).
add_test(NAME postprocess_overview_keeps_the_rows_of_studies_not_rerun
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/postprocess/test_verification_tables.py)
set_tests_properties(postprocess_overview_keeps_the_rows_of_studies_not_rerun PROPERTIES TIMEOUT 60)

# The installed package from another CMake project: install to a temporary prefix, then
# find_package(RbcSph) and a Poiseuille start-up program on RbcSph::sph (tests/package/).
add_test(NAME installed_package_builds_a_program_on_the_solver
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consume_installed_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(installed_package_builds_a_program_on_the_solver PROPERTIES TIMEOUT 600)

# The deal.II references and their sparse LU: their own executable with an MPI-initialising main.
add_executable(test_channel_flow reference_fem/test_channel_flow.cc reference_fem/test_sparse_lu.cc)
target_link_libraries(test_channel_flow PRIVATE rbc_reference_fem GTest::gtest)
rbc_use_deal_ii(test_channel_flow)
gtest_discover_tests(test_channel_flow DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${RBC_TEST_ENVIRONMENT})
# The immersed-boundary capsule (the SPH membrane laws in deal.II's Stokes flow; serial): its own
# executable with an MPI-initialising main.
add_executable(test_immersed_capsule coupling/test_immersed_capsule.cc)
target_link_libraries(test_immersed_capsule PRIVATE rbc_coupling_fem GTest::gtest)
rbc_use_deal_ii(test_immersed_capsule)
gtest_discover_tests(test_immersed_capsule DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${RBC_TEST_ENVIRONMENT})
# The same suite on two MPI ranks: every check must hold with the mesh distributed.
add_test(NAME test_channel_flow_on_two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:test_channel_flow>)
set_tests_properties(test_channel_flow_on_two_ranks PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;${RBC_TEST_ENVIRONMENT}")

# The fuzz target of the input readers (tests/fuzz/fuzz_inputs.cc): clang's libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer, built apart from the GCC build from the few
# sources it needs (no deal.II, no MPI), and run by ctest for 60 s from the seeds in tests/fuzz/corpus
# (new inputs go to build/fuzz-corpus, findings to build/fuzz-findings).
find_program(RBC_CLANGXX NAMES clang++ clang++-14)
if(RBC_CLANGXX)
  set(fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.cc
    ${PROJECT_SOURCE_DIR}/studies/harness/parameters.cc ${PROJECT_SOURCE_DIR}/studies/harness/probe_points.cc
    ${PROJECT_SOURCE_DIR}/studies/scenes/sph_numerics.cc ${PROJECT_SOURCE_DIR}/sph/physics.cc
    ${PROJECT_SOURCE_DIR}/sph/kernels.cc ${PROJECT_SOURCE_DIR}/reference_fem/channel_shape.cc)
  file(GLOB fuzz_headers ${PROJECT_SOURCE_DIR}/studies/*/*.h ${PROJECT_SOURCE_DIR}/sph/*.h
       ${PROJECT_SOURCE_DIR}/reference_fem/*.h)
  set(fuzz_binary ${PROJECT_BINARY_DIR}/bin/fuzz-inputs)
  add_custom_command(OUTPUT ${fuzz_binary}
    COMMAND ${RBC_CLANGXX} -std=c++17 -O1 -g -Wall -Wextra -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR} ${fuzz_sources} -o ${fuzz_binary}
    DEPENDS ${fuzz_sources} ${fuzz_headers}
    COMMENT "Building the fuzz target bin/fuzz-inputs (clang, libFuzzer)")
  add_custom_target(fuzz-inputs ALL DEPENDS ${fuzz_binary})
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz-corpus ${PROJECT_BINARY_DIR}/fuzz-findings)
  add_test(NAME fuzz_inputs_for_60_s
           COMMAND ${fuzz_binary} -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   -artifact_prefix=${PROJECT_BINARY_DIR}/fuzz-findings/
                   ${PROJECT_BINARY_DIR}/fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  set_tests_properties(fuzz_inputs_for_60_s PROPERTIES TIMEOUT 300)
else()
  message(WARNING "clang++ not found: the fuzz target tests/fuzz is not built (scripts/install-dependencies.sh "
                  "installs clang and libclang-rt-14-dev)")
endif()

# Micro-benchmarks of the SPH passes (Google Benchmark): build/bin/sph-benchmarks. Not a test:
# timings come from benchmarks, never from the test suite.
find_package(benchmark REQUIRED)
add_executable(sph-benchmarks benchmarks/bench_sph.cc)
target_link_libraries(sph-benchmarks PRIVATE rbc_studies benchmark::benchmark)
# The general core against one with only the Poiseuille scene's policies:
# one source, two links; tests/benchmarks/compare_policy_builds.sh compares them.
add_executable(sph-policy-cost-general benchmarks/policy_cost.cc)
target_link_libraries(sph-policy-cost-general PRIVATE rbc_sph)
add_executable(sph-policy-cost-only benchmarks/policy_cost.cc)
target_link_libraries(sph-policy-cost-only PRIVATE rbc_sph_poiseuille_policies)
# Both builds step the scene (a run, not a timing: the comparison is the script's).
add_test(NAME policy_cost_builds_step_the_scene
         COMMAND sh -c "$<TARGET_FILE:sph-policy-cost-general> 16 0.05 && $<TARGET_FILE:sph-policy-cost-only> 16 0.05")
