# The core library: no Python, no Blender.
include(engine_sources.cmake)
add_library(spheremesh_core STATIC ${SPHEREMESH_ENGINE_SOURCES} ${SPHEREMESH_IO_SOURCES})
# Internal headers are included by their folder under src/ ("simd/leaf_kernels.h").
target_include_directories(spheremesh_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(spheremesh_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE OpenMeshCore OpenMeshTools)
target_compile_definitions(spheremesh_core PRIVATE _USE_MATH_DEFINES)
# -fopenmp-simd: the width intervals' min/max loops vectorise without -ffast-math.
target_compile_options(spheremesh_core PRIVATE -Wall -Wextra -fopenmp-simd)
# OpenMP for the skinning solver's column blocks and per-vertex loops, and the measurement's
# per-point distances and boundary blocks (CHOLMOD already loads libgomp). Eigen's own GEMM threading stays off: parallelism is explicit, where it pays.
find_package(OpenMP REQUIRED)
target_link_libraries(spheremesh_core PRIVATE OpenMP::OpenMP_CXX)
target_compile_definitions(spheremesh_core PRIVATE EIGEN_DONT_PARALLELIZE)
spheremesh_set_kernel_options()
# CHOLMOD (SuiteSparse) for the skinning solver's sparse Cholesky; Debian ships no CMake config.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(spheremesh_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(spheremesh_core PRIVATE ${CHOLMOD_LIBRARY})

# The command-line tool, written to build/spheremesh as docs/interfaces.md fixes.
add_executable(spheremesh cli/main.cpp cli/command_line.cpp cli/approximate_command.cpp
               cli/evaluate_command.cpp cli/qem_command.cpp)
target_link_libraries(spheremesh PRIVATE spheremesh_core OpenMeshCore OpenMeshTools)
target_compile_options(spheremesh PRIVATE -Wall -Wextra)
set_target_properties(spheremesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
