cmake_minimum_required(VERSION 3.20)
project(spheremesh VERSION 0.1.0 LANGUAGES CXX)

# Sphere-meshes (Thiery, Guy, Boubekeur 2013): native engine, CLI, Python module and Blender add-on.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Rebuilds of a fresh clone (CI, a second build folder) reuse earlier compilations.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SPHEREMESH_BUILD_TESTS "Build the GoogleTest suite and register the CTest tests" ON)
option(SPHEREMESH_BUILD_PYTHON "Build the pybind11 module and the Blender add-on" ON)
option(SPHEREMESH_BUILD_BENCHMARKS "Build the benchmark programs (not tests)" ON)
option(SPHEREMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPHEREMESH_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (Clang only; implies SPHEREMESH_SANITIZE)" OFF)

if(SPHEREMESH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPHEREMESH_BUILD_FUZZERS needs Clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SPHEREMESH_SANITIZE ON)
  # Coverage feedback for libFuzzer in the engine too, not only in the targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SPHEREMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Real meshes for tests and benchmarks (docs/data.md), cached outside the source tree.
set(SPHEREMESH_MESH_DIR "$ENV{HOME}/.cache/spheremesh/meshes" CACHE PATH "Cache of the real test meshes")

add_subdirectory(native)

if(SPHEREMESH_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(SPHEREMESH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(SPHEREMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SPHEREMESH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
