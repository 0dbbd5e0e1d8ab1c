# Where particles and meshes meet: the one channel description, the cell's rest shape, error norms, SPH fields at
# arbitrary points, velocity profiles across a channel, distances between cell shapes.
add_library(rbc_coupling channel_geometry.cc error_norms.cc red_cell_shape.cc particle_interpolation.cc
            velocity_profile.cc shape_distance.cc)
target_include_directories(rbc_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_coupling PUBLIC rbc_sph rbc_reference_series)

# The coupled model that needs deal.II: the immersed-boundary capsule, the particle solver's
# membrane laws in the finite-element Stokes flow. Its own library, so that the rest of coupling/
# stays free of deal.II.
add_library(rbc_coupling_fem immersed_capsule.cc)
target_link_libraries(rbc_coupling_fem PUBLIC rbc_coupling rbc_reference_fem)
rbc_use_deal_ii(rbc_coupling_fem)
