cmake_minimum_required(VERSION 3.25)
project(rbc_sph_verification LANGUAGES C CXX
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

enable_testing()

add_subdirectory(sph)
add_subdirectory(reference_fem)
add_subdirectory(coupling)
add_subdirectory(studies)
add_subdirectory(tests)
