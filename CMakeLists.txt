cmake_minimum_required(VERSION 3.22)
project(CrawlerLab VERSION 0.1.0 LANGUAGES C CXX)

# Options ---------------------------------------------------------------------
option(CRAWLERLAB_BUILD_TESTS  "Build the GoogleTest suites"         ON)
option(CRAWLERLAB_BUILD_RENDER "Build the OpenGL renderer (OSMesa, libav) and the window" ON)
option(CRAWLERLAB_NATIVE       "Tune for this CPU (-march=native)"   OFF)
option(CRAWLERLAB_MPI          "crawlerlab sweep over MPI, when an MPI is found" ON)
option(CRAWLERLAB_SANITIZE     "Build every target with ASan + UBSan (its own build folder)" OFF)
option(CRAWLERLAB_FUZZ         "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(CRAWLERLAB_PYTHON       "The crawlerlab Python module (pybind11, numpy), when they are found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: trajectories must be the same bits with and without -march.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
if(CRAWLERLAB_NATIVE)
  add_compile_options(-march=native)
endif()

# SIMD kernels -----------------------------------------------------------------
# The x86-64 vector code: the AVX-512 steps (engine/crawler_simd.cpp, learning/*_avx512.cpp)
# and the AVX-512/AVX2 clones of the loops over lanes and of the yuv converter, each chosen at
# run time by the CPU. OFF, or on another processor, none of it is compiled (no intrinsics
# header is included) and the scalar paths run: the same bits either way.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(crawlerlab_x86_64 ON)
else()
  set(crawlerlab_x86_64 OFF)
endif()
option(CRAWLERLAB_SIMD "The x86-64 SIMD kernels, chosen at run time (x86-64 only)" ${crawlerlab_x86_64})
if(CRAWLERLAB_SIMD AND NOT crawlerlab_x86_64)
  message(STATUS "CRAWLERLAB_SIMD: off on ${CMAKE_SYSTEM_PROCESSOR} (x86-64 only)")
  set(CRAWLERLAB_SIMD OFF)
endif()
# The kernels share engine/sucker_physics.h and learning/q_update.h with the scalar paths:
# functions without a target attribute of their own, always inlined into the AVX-512 ones.
# GCC compiles that; clang refuses any call that passes a 512-bit vector to a function not
# compiled for AVX-512, inlined or not, so a clang build takes the scalar paths.
if(CRAWLERLAB_SIMD AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "CRAWLERLAB_SIMD: off with ${CMAKE_CXX_COMPILER_ID} (the kernels need GCC)")
  set(CRAWLERLAB_SIMD OFF)
endif()
if(CRAWLERLAB_SIMD)
  add_compile_definitions(CRAWLERLAB_SIMD=1)
endif()

# Sanitizers -------------------------------------------------------------------
# ASan + UBSan on every target; any UB is fatal so that a test fails on it. -O1 after the build
# type's flags: the suite stays fast enough to run whole, and the stacks stay readable.
set(CRAWLERLAB_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(CRAWLERLAB_SANITIZE)
  add_compile_options(-O1 -g1 ${CRAWLERLAB_SANITIZER_FLAGS})
  add_link_options(${CRAWLERLAB_SANITIZER_FLAGS})
  # Tests that bound a child's address space must not: ASan reserves terabytes for its shadow.
  add_compile_definitions(CRAWLERLAB_SANITIZED=1)
endif()
# Fuzzing: every library gets libFuzzer's coverage instrumentation and the sanitizers; only the
# fuzz/ executables link libFuzzer's main (-fsanitize=fuzzer, in fuzz/CMakeLists.txt).
if(CRAWLERLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CRAWLERLAB_FUZZ needs clang (configure with CC=clang CXX=clang++)")
  endif()
  add_compile_options(-O1 -g1 -fsanitize=fuzzer-no-link ${CRAWLERLAB_SANITIZER_FLAGS})
  add_link_options(${CRAWLERLAB_SANITIZER_FLAGS})
endif()

# The browser build (emcmake, scripts/build-web.sh): the lab alone, in web/ --------
if(EMSCRIPTEN)
  # The code reports errors by exceptions; emscripten leaves catching them off by default.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  add_subdirectory(web)
  return()
endif()

# Dependencies (Debian packages, see scripts/install-deps.sh) -----------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of checkpoints (store/run_folder.cpp)
find_package(benchmark REQUIRED)
if(CRAWLERLAB_MPI)
  # Optional: without MPI, `crawlerlab sweep` has --jobs and --shard but no mpirun mode.
  find_package(MPI COMPONENTS C)
  if(NOT MPI_C_FOUND)
    message(STATUS "MPI not found: crawlerlab sweep is built without MPI (--jobs and --shard only)")
  endif()
endif()

if(CRAWLERLAB_PYTHON AND (CRAWLERLAB_SANITIZE OR CRAWLERLAB_FUZZ))
  # An instrumented extension module needs the sanitizer runtime preloaded into python.
  message(STATUS "Python module: not in sanitizer or fuzz builds")
  set(CRAWLERLAB_PYTHON OFF)
endif()
if(CRAWLERLAB_PYTHON)
  # Debian's python3, which the python3-* packages (numpy, pytest, nbclient) are installed for,
  # over any other python3 earlier on PATH.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    # The static libraries go into the extension module too. -fno-semantic-interposition keeps
    # the calls inside a library as direct (and inlinable) as without PIC.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  else()
    message(STATUS "Python module: needs Python 3 (development files) and pybind11: not built")
    set(CRAWLERLAB_PYTHON OFF)
  endif()
endif()

# Modules: io <- engine <- learning <- store <- runner <- ui; engine, io <- render;
# store, render <- playback <- ui, python ---------------------------------------
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(learning)
add_subdirectory(store)
add_subdirectory(runner)
if(CRAWLERLAB_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(playback)
# Benchmarks are built even without tests: `crawlerlab bench` runs them.
add_subdirectory(tests/bench)
add_subdirectory(ui)
if(CRAWLERLAB_PYTHON)
  add_subdirectory(python)
endif()

if(CRAWLERLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRAWLERLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
