# Google Benchmark targets (not run by ctest): particle-steps per second on
# the percolation scenes. Run: build/benchmarks/percolationBenchmarks
add_executable(percolationBenchmarks percolationScenes.cpp)
target_link_libraries(percolationBenchmarks PRIVATE demLib benchmark::benchmark)

# Advance a cached state of the scenes (bit-for-bit and instruction-count
# comparisons of two builds: benchmarks/sameState, docs/performance.md)
add_executable(advanceState advanceState.cpp)
target_link_libraries(advanceState PRIVATE demLib)

# What the frozen packing costs a step of the frozen-bed percolation: the
# same fines with more frozen spheres where no fine comes (a timed case:
# build/benchmarks/packingCost)
add_executable(packingCost packingCost.cpp)
target_link_libraries(packingCost PRIVATE demLib)

# The side-by-side with OpenFOAM (benchmarks/peer/run)
add_subdirectory(peer)

# The DEM divided among sub-domains in one process against the serial run,
# on the dense lattice (a timed case: build/benchmarks/decomposedLattice)
add_executable(decomposedLattice decomposedLattice.cpp)
target_link_libraries(decomposedLattice PRIVATE demLib)

# The divided DEM in lockstep with the serial run and a serial run one ulp
# off, from a cached state (build/benchmarks/decomposedLockstep)
add_executable(decomposedLockstep decomposedLockstep.cpp)
target_link_libraries(decomposedLockstep PRIVATE demLib)

# Two cores two ways: 1 and 2 OpenMP threads against 1 and 2 sub-domains in
# threads, from a cached state (build/benchmarks/decomposedThreads)
add_executable(decomposedThreads decomposedThreads.cpp)
target_link_libraries(decomposedThreads PRIVATE demLib)

# The DEM divided among MPI ranks on the dense lattice, and the serial run
# (a timed case: benchmarks/mpiLatticeRun alternates them)
if(TARGET demLibMpi)
    add_executable(mpiLattice mpiLattice.cpp)
    target_link_libraries(mpiLattice PRIVATE demLibMpi)
endif()

# A cache line between two cores and back: the price of what two threads
# share every step, on the machine at hand (build/benchmarks/coreRoundTrip)
add_executable(coreRoundTrip coreRoundTrip.cpp)
find_package(Threads REQUIRED)
target_link_libraries(coreRoundTrip PRIVATE Threads::Threads)
