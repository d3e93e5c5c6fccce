# The portable build of the Python module `_spheremesh`, for the wheels: every line of code in it,
# the engine's and its dependencies', compiled by zig's clang for glibc 2.28 (Blender's own floor,
# manylinux_2_28) and linked statically (libc++, LLVM's OpenMP runtime, CHOLMOD and its orderings,
# METIS, and Eigen's BLAS and Cholesky as the BLAS/LAPACK CHOLMOD calls). The module then needs
# only libc, libm, libpthread and libdl.
#
# The top-level build configures this as its own project (bindings/CMakeLists.txt, target
# `wheels`), with the zig toolchain (zig_toolchain.cmake) and these inputs:
#   SPHEREMESH_DEPENDENCY_SOURCES  Debian's sources of SuiteSparse, Eigen and LLVM's OpenMP
#                                  (tools/fetch_debian_sources.sh)
#   SPHEREMESH_PYBIND11_INCLUDE    pybind11's headers
#   SPHEREMESH_PYTHON_ABIS         cp311;cp313, with SPHEREMESH_PYTHON_INCLUDE_<abi> (the folder of
#                                  Python.h) and SPHEREMESH_PYCONFIG_<abi> (that of pyconfig.h)
#   SPHEREMESH_NLOHMANN_INCLUDE    the folder holding nlohmann/
# and writes build/…/modules/<abi>/_spheremesh.cpython-<abi>-x86_64-linux-gnu.so.
cmake_minimum_required(VERSION 3.20)
project(spheremesh_portable C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../native/engine_sources.cmake)

set(sources ${SPHEREMESH_DEPENDENCY_SOURCES})
set(suitesparse ${sources}/SuiteSparse)
set(eigen ${sources}/eigen)

# LLVM's OpenMP runtime, static: zig ships none, and libgomp is GCC's.
include(ExternalProject)
set(openmp_build ${CMAKE_CURRENT_BINARY_DIR}/openmp)
ExternalProject_Add(llvm_openmp
  SOURCE_DIR ${sources}/openmp
  BINARY_DIR ${openmp_build}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE} -DCMAKE_BUILD_TYPE=Release
             -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DOPENMP_STANDALONE_BUILD=ON -DLIBOMP_ENABLE_SHARED=OFF
             -DOPENMP_ENABLE_LIBOMPTARGET=OFF -DLIBOMP_OMPD_SUPPORT=OFF -DLIBOMP_OMPT_SUPPORT=OFF
             -DLIBOMP_USE_HWLOC=OFF -DOPENMP_ENABLE_OMPT_TOOLS=OFF
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${openmp_build}/runtime/src/libomp.a)
add_library(openmp STATIC IMPORTED)
set_target_properties(openmp PROPERTIES IMPORTED_LOCATION ${openmp_build}/runtime/src/libomp.a)
file(MAKE_DIRECTORY ${openmp_build}/runtime/src)
target_include_directories(openmp INTERFACE ${openmp_build}/runtime/src)  # omp.h
target_compile_options(openmp INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fopenmp>)
add_dependencies(openmp llvm_openmp)

# BLAS and LAPACK as CHOLMOD's supernodal factorisation calls them (Fortran names, int
# indices): Eigen's reference BLAS, and Eigen's potrf for LAPACK.
file(GLOB eigen_f2c ${eigen}/blas/f2c/*.c)
add_library(eigen_blas STATIC ${eigen}/blas/double.cpp ${eigen}/blas/complex_double.cpp
            ${eigen}/blas/xerbla.cpp ${eigen_f2c}
            ${CMAKE_CURRENT_SOURCE_DIR}/lapack_cholesky_double.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lapack_cholesky_complex.cpp)
target_include_directories(eigen_blas PRIVATE ${eigen} ${eigen}/lapack)
target_compile_options(eigen_blas PRIVATE -w)

# CHOLMOD with the modules the skinning solver uses, its orderings and METIS; int indices only.
set(cholmod_modules Core Check Cholesky Supernodal Partition MatrixOps Modify)
set(suitesparse_sources ${suitesparse}/SuiteSparse_config/SuiteSparse_config.c
                        ${suitesparse}/COLAMD/Source/colamd.c ${suitesparse}/CCOLAMD/Source/ccolamd.c)
foreach(package AMD CAMD)
  string(TOLOWER ${package} prefix)
  file(GLOB package_sources ${suitesparse}/${package}/Source/${prefix}_*.c)
  list(APPEND suitesparse_sources ${package_sources})
  set_source_files_properties(${package_sources} PROPERTIES COMPILE_DEFINITIONS DINT)
endforeach()
foreach(module ${cholmod_modules})
  file(GLOB module_sources ${suitesparse}/CHOLMOD/${module}/cholmod_*.c)
  list(APPEND suitesparse_sources ${module_sources})
endforeach()
set(metis ${suitesparse}/metis-5.1.0)
file(GLOB metis_sources ${metis}/libmetis/*.c ${metis}/GKlib/*.c)
add_library(suitesparse STATIC ${suitesparse_sources} ${metis_sources})
target_include_directories(suitesparse
  PUBLIC ${suitesparse}/CHOLMOD/Include ${suitesparse}/SuiteSparse_config
  PRIVATE ${suitesparse}/AMD/Include ${suitesparse}/CAMD/Include ${suitesparse}/COLAMD/Include
          ${suitesparse}/CCOLAMD/Include ${metis}/include ${metis}/libmetis ${metis}/GKlib)
target_compile_definitions(suitesparse PRIVATE NDEBUG NDEBUG2 LINUX _FILE_OFFSET_BITS=64)
target_compile_options(suitesparse PRIVATE -w)
target_link_libraries(suitesparse PRIVATE eigen_blas)

# The engine, as the native build compiles it (native/engine_sources.cmake).
spheremesh_set_kernel_options()
add_library(engine STATIC ${SPHEREMESH_ENGINE_SOURCES})
target_include_directories(engine PUBLIC ${SPHEREMESH_NATIVE_DIR}/include ${eigen}
                           PRIVATE ${SPHEREMESH_NATIVE_DIR}/src ${SPHEREMESH_NLOHMANN_INCLUDE})
target_compile_definitions(engine PUBLIC EIGEN_DONT_PARALLELIZE PRIVATE _USE_MATH_DEFINES)
target_compile_options(engine PRIVATE -fopenmp-simd)
target_link_libraries(engine PUBLIC openmp PRIVATE suitesparse)

set(binding_sources module.cpp bind_approximation.cpp bind_geometry.cpp bind_skinning.cpp)
list(TRANSFORM binding_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/../)
foreach(abi ${SPHEREMESH_PYTHON_ABIS})
  string(SUBSTRING ${abi} 2 -1 version)
  add_library(module_${abi} MODULE ${binding_sources})
  target_include_directories(module_${abi} SYSTEM PRIVATE ${SPHEREMESH_PYBIND11_INCLUDE}
                             ${SPHEREMESH_PYTHON_INCLUDE_${abi}} ${SPHEREMESH_PYCONFIG_${abi}})
  target_link_libraries(module_${abi} PRIVATE engine suitesparse eigen_blas openmp)
  target_link_options(module_${abi} PRIVATE -s)
  set_target_properties(module_${abi} PROPERTIES PREFIX "" OUTPUT_NAME _spheremesh
    SUFFIX ".cpython-${version}-x86_64-linux-gnu.so" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/modules/${abi})
endforeach()
