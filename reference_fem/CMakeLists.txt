# What needs no deal.II (the channel as plain data, the exact and SUNDIALS-integrated startup
# flows) stays in its own library, so that SPH-only studies and tests never compile or link it.
add_library(rbc_reference_series channel_shape.cc startup_flow.cc startup_problem.cc startup_integration.cc
            gauss_legendre.cc)
target_include_directories(rbc_reference_series PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_reference_series
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared)

# The deal.II solvers: one library, one translation unit per solver (each takes 20-60 s). Nothing
# here includes the particle solver (sph/): what joins the two is in coupling/.
add_library(rbc_reference_fem channel_flow.cc sparse_lu.cc convergence_table.cc)
target_include_directories(rbc_reference_fem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_reference_fem PUBLIC rbc_reference_series)
rbc_use_deal_ii(rbc_reference_fem)
# reference_fem/sparse_lu calls UMFPACK itself (libsuitesparse-dev).
find_library(RBC_UMFPACK_LIBRARY umfpack REQUIRED)
target_link_libraries(rbc_reference_fem PRIVATE ${RBC_UMFPACK_LIBRARY})
