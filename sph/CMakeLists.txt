# The particle solver: depends on Eigen and OpenMP only (architecture.md).
add_library(rbc_sph
  kernels.cc
  particles.cc
  cell_list.cc
  neighbour_list.cc
  physics.cc
  simulation.cc
  implicit_viscosity.cc
  channel_fill.cc
  contour.cc
  membrane.cc)
target_include_directories(rbc_sph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
