cmake_minimum_required(VERSION 3.20)
# C is enabled because FindHDF5 probes the C compiler wrapper.
project(vesph LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The pair passes use the build machine's vector instructions (engine/CMakeLists.txt);
# turn off for a binary that must run on other CPUs than the one that built it.
option(VESPH_NATIVE "Vectorise the pair passes for the build machine (-march=native)" ON)
# Optional components: a cluster or install build may leave out the tests (GoogleTest)
# and the benchmarks (Google Benchmark); the engine, studies, fitting and CLI are the product.
option(VESPH_BUILD_TESTS "Build the GoogleTest suite and register it with CTest" ON)
option(VESPH_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
# A cluster build: `mpirun -np P vesph run STUDY` runs the study's runs as a task farm over
# the ranks (Open MPI from Debian). Off, vesph has no MPI dependency at all.
option(VESPH_MPI "Build the MPI task farm of study runs into vesph" OFF)
# Eigen's alignment of fixed-size types (a quaternion crosses between files) must be
# the same in every file, whatever instruction set a file is compiled for, and the
# same as in Debian's Ceres: the SSE2 baseline's 16 bytes.
add_compile_definitions(EIGEN_MAX_STATIC_ALIGN_BYTES=16)
add_compile_options(-Wall -Wextra)
# sqrt without the errno branch: the pair loop takes one per pair.
add_compile_options(-fno-math-errno)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Ceres REQUIRED)
if(VESPH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()
if(VESPH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VESPH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The commit the build was configured at, written into every run.h5 and study.h5; only a
# generated file holds it (engine/io/version.hpp), so that a new commit recompiles that one
# file (a per-file define would change the target's flags.make, which recompiles them all).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE VESPH_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VESPH_VERSION)
  set(VESPH_VERSION "unknown (not built from a git checkout)")
endif()

add_subdirectory(engine)
add_subdirectory(fitting)
add_subdirectory(studies)
add_subdirectory(app)

if(VESPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

# `cmake --install build --prefix P` gives P/bin/vesph and its figure scripts in
# P/share/vesph/scripts/figures, where the installed binary looks first (app/figure_scripts.hpp).
include(GNUInstallDirs)
install(TARGETS vesph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scripts/figures DESTINATION ${CMAKE_INSTALL_DATADIR}/vesph/scripts
        FILES_MATCHING PATTERN "*.py")
