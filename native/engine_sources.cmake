# The engine's sources and their per-file compile options, shared by the native build (this
# folder's CMakeLists.txt) and the portable build of the wheels (bindings/portable/).
set(SPHEREMESH_NATIVE_DIR ${CMAKE_CURRENT_LIST_DIR})

# Everything the Python module needs: no file formats, no OpenMesh.
set(SPHEREMESH_ENGINE_SOURCES
    aabb_tree.cpp approximation.cpp approximation_error.cpp boundary_mesh.cpp
    collapse_hierarchy.cpp cpu_features.cpp decimation.cpp deformation.cpp directional_width.cpp
    hierarchy_file.cpp hierarchy_refit.cpp leaf_kernels_avx2.cpp leaf_kernels_avx512.cpp
    leaf_kernels_baseline.cpp level_refinement.cpp mesh_adjacency.cpp mesh_preparation.cpp
    skinning_weights.cpp sphere_fit.cpp sphere_mesh.cpp sphere_mesh_distance.cpp
    sphere_mesh_json.cpp sphere_quadric.cpp supernodal_cholesky.cpp supernodal_solve_avx2.cpp
    supernodal_solve_baseline.cpp surface_sampling.cpp triangle_mesh.cpp triangle_mesh_distance.cpp
    vertex_quadrics.cpp)
list(TRANSFORM SPHEREMESH_ENGINE_SOURCES PREPEND ${SPHEREMESH_NATIVE_DIR}/src/)
# Mesh files (our own readers, OpenMesh's writers) and the QEM baseline: the CLI and the tests only.
set(SPHEREMESH_IO_SOURCES mesh_io.cpp qem_simplification.cpp io/mesh_reading.cpp io/off_reader.cpp
    io/ply_reader.cpp io/stl_reader.cpp io/obj_reader.cpp)
list(TRANSFORM SPHEREMESH_IO_SOURCES PREPEND ${SPHEREMESH_NATIVE_DIR}/src/)

# The supernodal solve and the leaf kernels are compiled a second time for AVX2 (the leaf kernels
# a third time for AVX-512), picked at run time (src/supernodal_solve_kernel.h,
# src/leaf_kernels.h); the rest keeps the baseline target. Source properties belong to the
# directory that adds the sources, so each build calls this itself.
function(spheremesh_set_kernel_options)
  set(src ${SPHEREMESH_NATIVE_DIR}/src)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
    set_source_files_properties(${src}/supernodal_solve_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    # The leaf kernels without FMA: the same bits as the baseline build (src/leaf_kernels.h).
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
