cmake_minimum_required(VERSION 3.18)
project(percolation LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# For maintainers: the standard library's bounds and precondition checks
# (an index out of range aborts with its place); slower, off by default.
option(PERCOLATION_ASSERTIONS "Build with the standard library's assertions (_GLIBCXX_ASSERTIONS)" OFF)
if(PERCOLATION_ASSERTIONS)
    add_compile_definitions(_GLIBCXX_ASSERTIONS)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

add_subdirectory(demLib)

option(PERCOLATION_TESTS "Build the tests" ON)
if(PERCOLATION_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

option(PERCOLATION_BENCHMARKS "Build the Google Benchmark targets" ON)
if(PERCOLATION_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(benchmarks)
endif()

add_subdirectory(utilities)
