# Benchmarks print figures; they are not tests. Run them from the build tree, e.g.
#   build/benchmarks/decimation_benchmark ~/.cache/spheremesh/meshes
find_package(meshoptimizer REQUIRED)

add_executable(decimation_benchmark decimation_benchmark.cpp)
target_link_libraries(decimation_benchmark PRIVATE spheremesh_core meshoptimizer::meshoptimizer)
