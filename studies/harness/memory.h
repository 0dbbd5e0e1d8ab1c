// The memory a scene needs against what the machine has (docs/architecture.md, "Faults"): a scene
// that would not fit is refused before it is made, with the estimate in the message, instead of
// failing in an allocation or being killed by the kernel part-way.
#pragma once

#include <cstddef>
#include <string>

namespace studies {

// The resident memory a simulation holds, at most: a fixed part and a part per particle, over the
// bench's scenes, rounded up. `rbc-study bench` reports resident_bytes_per_particle for each: the
// fluid channel 480 B at 1e6 particles, 510 B at 1e5, 550 B at 1e4 (1050 B at 1e3, where the fixed
// part weighs); the parachute cell (membrane, two phases) 1010 B and 1490 to 1610 B with implicit
// viscosity, at 2065 particles. tests/studies/cost/test_bench.cc holds every case below these. The
// particle arrays are 36 numbers of 8 bytes; the rest is the neighbour list, the cell list and the
// passes' work arrays.
constexpr double fixed_simulation_bytes = 4.0 * 1024 * 1024;
constexpr double fluid_bytes_per_particle = 700.0;  // the start-up and the contraction-flow scenes
constexpr double cell_bytes_per_particle = 2000.0;  // the scenes with a cell

// The process's resident memory (VmRSS of /proc/self/status), bytes.
std::size_t resident_bytes();
// Gives the heap's free pages back to the system (malloc_trim), so that the resident memory grows
// by what is allocated next instead of reusing them.
void release_free_memory();

// The memory a new allocation may take: MemAvailable of /proc/meminfo, less if the process's
// control group is limited (memory.max less memory.current); 0 if neither can be read.
double available_memory_bytes();

// The memory a simulation of `particles` particles at `bytes_per_particle` holds.
double simulation_bytes(double particles, double bytes_per_particle);

// Throws InputError when a simulation of `particles` particles at `bytes_per_particle` needs more
// than the available memory: `what` (the scene, and the parameter and value that size it), the
// estimate, the memory, and what is allowed.
void require_memory_for(double particles, double bytes_per_particle, const std::string& what);

}  // namespace studies
