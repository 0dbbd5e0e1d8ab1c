# Where particles and meshes meet: the one channel description, the cell's rest shape, error norms, SPH fields at
# arbitrary points, velocity profiles across a channel, distances between cell shapes.
add_library(rbc_coupling channel_geometry.cc error_norms.cc red_cell_shape.cc particle_interpolation.cc
            velocity_profile.cc shape_distance.cc)
target_include_directories(rbc_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_coupling PUBLIC rbc_sph rbc_reference_series)
