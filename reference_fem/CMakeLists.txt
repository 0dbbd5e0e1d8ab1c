# Mesh-based and exact references. The series solutions need no deal.II and stay in their own
# small library, so that SPH-only studies and tests do not compile or link deal.II for them.
add_library(rbc_reference_series startup_flow.cc)
target_include_directories(rbc_reference_series PUBLIC ${PROJECT_SOURCE_DIR})
