# The engine's sources and their per-file compile options, shared by the native build (this
# folder's CMakeLists.txt) and the portable build of the wheels (bindings/portable/).
set(SPHEREMESH_NATIVE_DIR ${CMAKE_CURRENT_LIST_DIR})

# Everything the Python module needs: no file formats, no OpenMesh. By folder (docs/design.md,
# "Reading the engine").
set(SPHEREMESH_ENGINE_SOURCES
    core/mesh_adjacency.cpp core/mesh_preparation.cpp core/sphere_mesh.cpp core/triangle_mesh.cpp
    io/hierarchy_file.cpp io/sphere_mesh_json.cpp
    simplify/approximation.cpp simplify/collapse_hierarchy.cpp simplify/decimation.cpp
    simplify/directional_width.cpp simplify/sphere_fit.cpp simplify/sphere_quadric.cpp
    simplify/vertex_quadrics.cpp
    fit/level_refinement.cpp
    measure/aabb_tree.cpp measure/approximation_error.cpp measure/boundary_mesh.cpp measure/measured_union.cpp
    measure/sphere_mesh_distance.cpp measure/surface_sampling.cpp measure/triangle_mesh_distance.cpp
    rig/deformation.cpp rig/hierarchy_refit.cpp rig/skinning_weights.cpp rig/supernodal_cholesky.cpp
    simd/cpu_features.cpp simd/leaf_kernels_avx2.cpp simd/leaf_kernels_avx512.cpp
    simd/leaf_kernels_baseline.cpp simd/supernodal_solve_avx2.cpp simd/supernodal_solve_baseline.cpp)
list(TRANSFORM SPHEREMESH_ENGINE_SOURCES PREPEND ${SPHEREMESH_NATIVE_DIR}/src/)
# Mesh files (our own readers, OpenMesh's writers) and the QEM baseline: the CLI and the tests only.
set(SPHEREMESH_IO_SOURCES io/mesh_io.cpp io/mesh_reading.cpp io/off_reader.cpp io/ply_reader.cpp
    io/stl_reader.cpp io/obj_reader.cpp baseline/qem_simplification.cpp)
list(TRANSFORM SPHEREMESH_IO_SOURCES PREPEND ${SPHEREMESH_NATIVE_DIR}/src/)

# The supernodal solve and the leaf kernels are compiled a second time for AVX2 (the leaf kernels
# a third time for AVX-512), picked at run time (src/simd/supernodal_solve_kernel.h,
# src/simd/leaf_kernels.h); the rest keeps the baseline target. Source properties belong to the
# directory that adds the sources, so each build calls this itself.
function(spheremesh_set_kernel_options)
  set(src ${SPHEREMESH_NATIVE_DIR}/src/simd)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
    set_source_files_properties(${src}/supernodal_solve_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    # The leaf kernels without FMA: the same bits as the baseline build (src/simd/leaf_kernels.h).
    set_source_files_properties(${src}/leaf_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
    # Clang 18 and 19 also want -mevex512 for 512-bit vectors (what Eigen's AVX-512 packets are).
    set(evex512 "$<$<AND:$<CXX_COMPILER_ID:Clang>,$<VERSION_GREATER_EQUAL:$<CXX_COMPILER_VERSION>,18>>:-mevex512>")
    set_source_files_properties(${src}/leaf_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                                "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma;-ffp-contract=off;${evex512}")
  endif()
  # -Wno-psabi: the fit lanes (32-byte vectors) pass between functions private to the file,
  # where the ABI note GCC gives for them without AVX does not matter.
  set_source_files_properties(${src}/leaf_kernels_baseline.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
endfunction()
