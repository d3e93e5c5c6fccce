# The core library: no Python, no Blender. Every file in src/ belongs to it.
file(GLOB SPHEREMESH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(spheremesh_core STATIC ${SPHEREMESH_CORE_SOURCES})
target_include_directories(spheremesh_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spheremesh_core PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore OpenMeshTools nlohmann_json::nlohmann_json)
target_compile_definitions(spheremesh_core PRIVATE _USE_MATH_DEFINES)
# -fopenmp-simd: the width intervals' min/max loops vectorise without -ffast-math.
target_compile_options(spheremesh_core PRIVATE -Wall -Wextra -fopenmp-simd)
# OpenMP for the skinning solver's column blocks and per-vertex loops, and the measurement's
# per-point distances and boundary blocks (CHOLMOD already loads libgomp). Eigen's own GEMM threading stays off: parallelism is explicit, where it pays.
find_package(OpenMP REQUIRED)
target_link_libraries(spheremesh_core PRIVATE OpenMP::OpenMP_CXX)
target_compile_definitions(spheremesh_core PRIVATE EIGEN_DONT_PARALLELIZE)
# The supernodal solve and the leaf kernels are compiled a second time for AVX2 (the leaf kernels
# a third time for AVX-512), picked at run time (src/supernodal_solve_kernel.h,
# src/leaf_kernels.h); the rest keeps the baseline target.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(src/supernodal_solve_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  # The leaf kernels too, without FMA: the same bits as the baseline build (src/leaf_kernels.h).
  set_source_files_properties(src/leaf_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  set_source_files_properties(src/leaf_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma;-ffp-contract=off")
endif()
# -Wno-psabi: the fit lanes (32-byte vectors) pass between functions private to the file, where
# the ABI note GCC gives for them without AVX does not matter.
set_source_files_properties(src/leaf_kernels_baseline.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
# CHOLMOD (SuiteSparse) for the skinning solver's sparse Cholesky; Debian ships no CMake config.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(spheremesh_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(spheremesh_core PRIVATE ${CHOLMOD_LIBRARY})

# The command-line tool, written to build/spheremesh as CONTRACT.md fixes.
file(GLOB SPHEREMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(spheremesh ${SPHEREMESH_CLI_SOURCES})
target_link_libraries(spheremesh PRIVATE spheremesh_core OpenMeshCore OpenMeshTools nlohmann_json::nlohmann_json)
target_compile_options(spheremesh PRIVATE -Wall -Wextra)
set_target_properties(spheremesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
