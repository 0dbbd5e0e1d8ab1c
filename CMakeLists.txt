cmake_minimum_required(VERSION 3.25)
project(rbc_sph_verification VERSION 1.0.0 LANGUAGES C CXX
        DESCRIPTION "Verification harness for SPH simulations of red blood cells in microchannels")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)

# The instruction set of optimised builds: RBC_MARCH (-march=RBC_MARCH), by default x86-64-v2
# (SSE4.2, POPCNT: every x86-64 machine since about 2009, and results bitwise the same on all of
# them) where the compiler targets x86-64, none elsewhere (aarch64 and others build with the
# compiler's default). -DRBC_MARCH=native is faster on the build machine only; -DRBC_MARCH= off.
# A -march already in CMAKE_CXX_FLAGS or CMAKE_CXX_FLAGS_RELEASE is left as it is.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v2 RBC_COMPILER_HAS_X86_64_V2)
if(RBC_COMPILER_HAS_X86_64_V2)
  set(rbc_default_march x86-64-v2)
else()
  set(rbc_default_march "")
endif()
set(RBC_MARCH "${rbc_default_march}" CACHE STRING "-march of optimised builds (empty: the compiler's default)")
if(RBC_MARCH AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" MATCHES "-march=")
  string(MAKE_C_IDENTIFIER "RBC_COMPILER_HAS_MARCH_${RBC_MARCH}" rbc_march_check)
  check_cxx_compiler_flag(-march=${RBC_MARCH} ${rbc_march_check})
  if(NOT ${rbc_march_check})
    message(FATAL_ERROR "RBC_MARCH = '${RBC_MARCH}': the compiler refuses -march=${RBC_MARCH}; allowed: an "
                        "architecture it knows (x86-64-v2, native, ...) or empty for its default")
  endif()
  add_compile_options($<$<AND:$<COMPILE_LANGUAGE:CXX>,$<NOT:$<CONFIG:Debug>>>:-march=${RBC_MARCH}>)
endif()

# The instruction set of the SPH core (sph/): RBC_SPH_MARCH, by default native, the build
# machine's own, where the compiler knows it. The core's pair loops run in SIMD lanes (sph/lanes.h)
# where the instruction set holds four doubles or more in a register (AVX2, AVX-512), the pair
# passes about twice as fast as scalar ones on an AVX-512 machine
# (docs/verification/cost-and-performance.md, "The cost of a pair"). Its
# results are the same to round-off on every machine; -DRBC_SPH_MARCH=x86-64-v2 gives a core with
# scalar pair loops whose results are bitwise the same on every x86-64 machine.
check_cxx_compiler_flag(-march=native RBC_COMPILER_HAS_MARCH_NATIVE)
if(RBC_COMPILER_HAS_MARCH_NATIVE)
  set(rbc_default_sph_march native)
else()
  set(rbc_default_sph_march "${RBC_MARCH}")
endif()
set(RBC_SPH_MARCH "${rbc_default_sph_march}" CACHE STRING
    "-march of the SPH core in optimised builds (empty: that of the rest of the build)")
if(RBC_SPH_MARCH AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" MATCHES "-march=")
  string(MAKE_C_IDENTIFIER "RBC_COMPILER_HAS_MARCH_${RBC_SPH_MARCH}" rbc_sph_march_check)
  check_cxx_compiler_flag(-march=${RBC_SPH_MARCH} ${rbc_sph_march_check})
  if(NOT ${rbc_sph_march_check})
    message(FATAL_ERROR "RBC_SPH_MARCH = '${RBC_SPH_MARCH}': the compiler refuses -march=${RBC_SPH_MARCH}; allowed: "
                        "an architecture it knows (native, x86-64-v2, ...) or empty for RBC_MARCH's")
  endif()
  # No contraction of a * b + c into one rounding: a loop the compiler vectorises over the particles
  # would otherwise round its vector body and its scalar remainder differently, and a particle's
  # bits would depend on which thread's range it fell in.
  set(RBC_SPH_COMPILE_OPTIONS $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<NOT:$<CONFIG:Debug>>>:-march=${RBC_SPH_MARCH}>
                              -ffp-contract=off)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)
# deal.II links the OpenMPI build of HDF5; two HDF5 libraries in one binary are undefined
# behaviour, so every target here uses that same parallel build (docs/architecture.md, pitfalls).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Found a serial HDF5 (${HDF5_C_LIBRARIES}); install libhdf5-openmpi-dev")
endif()
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
# deal.II is used by reference_fem/ and what links it only. Its optimised library in every
# configuration (the debug one would need DEBUG defined consistently in every user).
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
include(${DEAL_II_TARGET_CONFIG})  # the imported targets deal.ii (optimised), deal.ii.g
function(rbc_use_deal_ii target)
  target_include_directories(${target} SYSTEM PRIVATE ${DEAL_II_INCLUDE_DIRS})
  target_compile_definitions(${target} PRIVATE ${DEAL_II_USER_DEFINITIONS})
  target_link_libraries(${target} PRIVATE deal.ii)
endfunction()

include(GNUInstallDirs)
enable_testing()

add_subdirectory(sph)
add_subdirectory(reference_fem)
add_subdirectory(coupling)
add_subdirectory(studies)
add_subdirectory(tests)

# Installed: the particle solver as a CMake package (find_package(RbcSph), target RbcSph::sph: the
# library and its headers, <sph/simulation.h> ...), the rbc-study command, its parameter files and
# the postprocess scripts it runs (share/rbc-sph/). tests/package/ builds a program against it.
include(CMakePackageConfigHelpers)
install(TARGETS rbc_sph EXPORT RbcSphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY sph/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sph FILES_MATCHING PATTERN "*.h")
install(EXPORT RbcSphTargets NAMESPACE RbcSph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RbcSph)
configure_package_config_file(cmake/RbcSphConfig.cmake.in ${PROJECT_BINARY_DIR}/RbcSphConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RbcSph)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/RbcSphConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/RbcSphConfig.cmake ${PROJECT_BINARY_DIR}/RbcSphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RbcSph)
install(TARGETS rbc-study RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY postprocess/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rbc-sph/postprocess
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY studies/prm/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rbc-sph/prm)
