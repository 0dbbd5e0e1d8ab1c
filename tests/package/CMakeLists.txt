# A project of its own that builds on the installed particle solver, as a user's would:
#   cmake -S tests/package -B BUILD -DCMAKE_PREFIX_PATH=PREFIX && cmake --build BUILD && BUILD/poiseuille_startup
# (tests/package/consume_installed_package.sh installs the harness to a temporary prefix and does this).
cmake_minimum_required(VERSION 3.25)
project(rbc_sph_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(RbcSph 1.0 REQUIRED)
add_executable(poiseuille_startup poiseuille_startup.cc)
target_compile_options(poiseuille_startup PRIVATE -Wall -Wextra)
target_link_libraries(poiseuille_startup PRIVATE RbcSph::sph)
