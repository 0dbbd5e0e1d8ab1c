# Exact and SUNDIALS-integrated references of the startup flows need no deal.II: they stay in
# their own library, so that SPH-only studies and tests do not compile or link deal.II for them.
add_library(rbc_reference_series startup_flow.cc startup_problem.cc startup_integration.cc)
target_include_directories(rbc_reference_series PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_reference_series
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared)

# The deal.II solvers: one library, one translation unit per solver (each takes 20-60 s).
add_library(rbc_reference_fem channel_flow.cc)
target_include_directories(rbc_reference_fem PUBLIC ${PROJECT_SOURCE_DIR})
rbc_use_deal_ii(rbc_reference_fem)
