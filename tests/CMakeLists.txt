# Tests of demLib: unit tests (label unit) and verification against results
# derived outside the code (label verification). One executable per file;
# every GoogleTest case becomes one ctest test.
#   ctest -L unit            fast checks of functions and bookkeeping
#   ctest -L verification    physics against theory, benchmarks, independent integration

include(GoogleTest)

# percolationTest(<target> <label> <sources...> [PROCESSORS n]): PROCESSORS
# reserves n ctest slots for tests that run OpenMP threads, so that
# "ctest -j" does not oversubscribe the cores, and makes idle OpenMP threads
# sleep (OMP_WAIT_POLICY=passive): busy-waiting threads that share a core
# with other work ran the two-thread test 6 to 20 times slower (0.5 s alone,
# 11 s beside another test, 15 s on a loaded machine; 2.6 s passive).
function(percolationTest name label)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "PROCESSORS" "")
    if(NOT arg_PROCESSORS)
        set(arg_PROCESSORS 1)
    endif()
    add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE demLib GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    set(environment "")
    if(arg_PROCESSORS GREATER 1)
        set(environment ENVIRONMENT OMP_WAIT_POLICY=passive)
    endif()
    gtest_discover_tests(${name}
        PROPERTIES LABELS ${label} TIMEOUT 120 PROCESSORS ${arg_PROCESSORS} ${environment}
        DISCOVERY_TIMEOUT 30)
endfunction()

percolationTest(contactLawTest unit unit/ContactLawTest.cpp)
percolationTest(parameterValidationTest unit unit/ParameterValidationTest.cpp)
percolationTest(neighbourSearchTest unit unit/NeighbourSearchTest.cpp)
percolationTest(timeStepTest unit unit/TimeStepTest.cpp)
percolationTest(insertionTest unit unit/InsertionTest.cpp)
percolationTest(wallContactTest unit unit/WallContactTest.cpp)
percolationTest(dragLawTest unit unit/DragLawTest.cpp)
percolationTest(voidFractionTest unit unit/VoidFractionTest.cpp)
percolationTest(holdUpTest unit unit/HoldUpTest.cpp)
percolationTest(threadTunerTest unit unit/ThreadTunerTest.cpp)
percolationTest(holdUpProfilesTest unit unit/HoldUpProfilesTest.cpp)

percolationTest(normalImpactTest verification verification/NormalImpactTest.cpp)
percolationTest(obliqueImpactTest verification verification/ObliqueImpactTest.cpp)
percolationTest(rollingResistanceTest verification verification/RollingResistanceTest.cpp)
percolationTest(energyConservationTest verification verification/EnergyConservationTest.cpp)
percolationTest(restartTest verification verification/RestartTest.cpp)
percolationTest(sieveTest verification verification/SieveTest.cpp)
percolationTest(threadIndependenceTest verification verification/ThreadIndependenceTest.cpp PROCESSORS 2)
percolationTest(spatialSortTest verification verification/SpatialSortTest.cpp PROCESSORS 2)
percolationTest(groupForcesTest verification verification/GroupForcesTest.cpp)
percolationTest(frozenGroupTest verification verification/FrozenGroupTest.cpp)
percolationTest(movingWallTest verification verification/MovingWallTest.cpp)
percolationTest(contactHistoryTest verification verification/ContactHistoryTest.cpp)
percolationTest(wallNearMaskTest verification verification/WallNearMaskTest.cpp)
percolationTest(grooveRollOffTest verification verification/GrooveRollOffTest.cpp PROCESSORS 2)
# the divided DEM against the serial run (sub-domains as threads of one
# process): label parallel, with the solver's MPI runs
percolationTest(decompositionTest parallel verification/DecompositionTest.cpp PROCESSORS 2)
percolationTest(floatingPointTrapTest unit unit/FloatingPointTrapTest.cpp)
percolationTest(guardTest unit unit/GuardTest.cpp)
percolationTest(contactKernelTest unit unit/ContactKernelTest.cpp)
percolationTest(checkpointIntegrityTest unit unit/CheckpointIntegrityTest.cpp)

# The mutation list of tests/mutants/run (a check of the tests, run by hand)
# against the sources: every mutant's line still in its file, once, so that
# a change of the code cannot leave a mutant pointing at nothing
# (not in the mutation run's own scratch copy, which holds no list)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run)
    add_test(NAME mutation_list_names_lines_that_are_in_the_sources
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run --check)
    set_tests_properties(mutation_list_names_lines_that_are_in_the_sources PROPERTIES LABELS unit TIMEOUT 60)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/coupled/CMakeLists.txt)
    add_subdirectory(coupled)
endif()

# The divided DEM over MPI ranks (demLibMpi, run by mpirun) against the same
# division in threads of one process: label parallel
if(TARGET demLibMpi)
    find_program(MPIEXEC_COMMAND NAMES mpirun mpiexec)
    add_executable(mpiRanksTest parallel/MpiRanksTest.cpp)
    target_link_libraries(mpiRanksTest PRIVATE demLibMpi GTest::gtest)
    target_include_directories(mpiRanksTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_options(mpiRanksTest PRIVATE -Wall -Wextra)
    foreach(ranks 2 3 4)
        add_test(NAME dem_divided_among_${ranks}_mpi_ranks_follows_its_threads_bit_for_bit_and_stops_together
            COMMAND ${MPIEXEC_COMMAND} --oversubscribe --bind-to none -np ${ranks} $<TARGET_FILE:mpiRanksTest>)
        # Open MPI refuses root unless told; idle ranks yield their core
        set_tests_properties(dem_divided_among_${ranks}_mpi_ranks_follows_its_threads_bit_for_bit_and_stops_together PROPERTIES
            LABELS parallel TIMEOUT 300 PROCESSORS 2
            ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
    endforeach()
endif()
