# Benchmarks print figures; they are not tests. Run them from the build tree, e.g.
#   build/benchmarks/decimation_benchmark ~/.cache/spheremesh/meshes
find_package(meshoptimizer REQUIRED)
find_package(OpenMP REQUIRED)  # the refit figure on one thread

add_executable(decimation_benchmark decimation_benchmark.cpp)
target_link_libraries(decimation_benchmark PRIVATE spheremesh_core meshoptimizer::meshoptimizer)

# Issue 4's figures: factorisation, weights, level switch and refit, beside their goals.
#   build/benchmarks/skinning_benchmark ~/.cache/spheremesh/meshes
add_executable(skinning_benchmark skinning_benchmark.cpp)
# CHOLMOD directly too, for --compare-solvers (found by native/CMakeLists.txt).
target_include_directories(skinning_benchmark PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(skinning_benchmark PRIVATE spheremesh_core ${CHOLMOD_LIBRARY} OpenMP::OpenMP_CXX)

# Issue 19's figures: read, preparation, hierarchy and last fit beside meshoptimizer, per step.
#   build/benchmarks/pipeline_benchmark ~/.cache/spheremesh/meshes [--busy-core]
add_executable(pipeline_benchmark pipeline_benchmark.cpp)
target_link_libraries(pipeline_benchmark PRIVATE spheremesh_core meshoptimizer::meshoptimizer)
# It runs the engine with the CLI's OpenMP wait policy (native/cli/passive_waiting.h).
target_include_directories(pipeline_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/native/cli)
