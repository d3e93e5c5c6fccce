# The Python module `_spheremesh`, built twice from the same sources:
# - for this machine: Debian 12's Python 3.11, linked to the system's libraries, beside the add-on
#   staged in build/blender/addons/sphere_meshes/ (Debian's Blender 3.4, the Python tests);
# - as self-contained manylinux wheels, one per Python ABI that official Blenders embed
#   (`--target wheels`: cp311 for 4.2-5.0, cp313 for 5.1+), by the portable build (portable/),
#   for the extension (`--target extension`).

# The folder a tools/ script keeps in ~/.cache/spheremesh, looked up offline: the build never
# fetches (tools/install_dependencies.sh does, first).
function(spheremesh_cached_folder variable script)
  execute_process(COMMAND bash ${script} --offline ${ARGN} OUTPUT_VARIABLE folder OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_VARIABLE why RESULT_VARIABLE missing)
  if(missing)
    message(FATAL_ERROR "${why}")
  endif()
  set(${variable} ${folder} PARENT_SCOPE)
endfunction()

# pybind11 (Debian 12's 2.10 predates NumPy 2), auditwheel, patchelf and zig from PyPI, in the
# build-tools venv.
file(STRINGS ${PROJECT_SOURCE_DIR}/tools/build_requirements.txt SPHEREMESH_BUILD_REQUIREMENTS)
spheremesh_cached_folder(SPHEREMESH_BUILD_VENV ${PROJECT_SOURCE_DIR}/tools/cached_venv.sh ${SPHEREMESH_BUILD_REQUIREMENTS})
set(SPHEREMESH_BUILD_VENV ${SPHEREMESH_BUILD_VENV} PARENT_SCOPE)  # tests/ checks the wheels with it
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3.11)
  set(Python_EXECUTABLE /usr/bin/python3.11)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)

find_package(pybind11 2.12 REQUIRED CONFIG NO_DEFAULT_PATH
             PATHS ${SPHEREMESH_BUILD_VENV}/lib/python3.11/site-packages/pybind11/share/cmake/pybind11)

set(SPHEREMESH_BINDING_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/bind_approximation.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/bind_geometry.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/bind_skinning.cpp)
set(SPHEREMESH_ADDON_DIR ${PROJECT_BINARY_DIR}/blender/addons/sphere_meshes)

pybind11_add_module(_spheremesh ${SPHEREMESH_BINDING_SOURCES})
target_link_libraries(_spheremesh PRIVATE spheremesh_core)
set_target_properties(_spheremesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SPHEREMESH_ADDON_DIR})

# Copy the add-on's Python package next to the module on every build.
file(GLOB_RECURSE SPHEREMESH_ADDON_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/addon/*.py)
add_custom_target(sphere_meshes_addon ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/addon ${SPHEREMESH_ADDON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/_spheremesh.pyi ${SPHEREMESH_ADDON_DIR}/
  DEPENDS ${SPHEREMESH_ADDON_FILES}
  COMMENT "Staging the Blender add-on in ${SPHEREMESH_ADDON_DIR}")
add_dependencies(_spheremesh sphere_meshes_addon)

# The wheels: the module built once more per Python ABI by the portable build (portable/), every
# line compiled by zig's clang for glibc 2.28 and linked statically, then packed and checked by
# auditwheel (tools/build_wheel.py), which tags it manylinux_2_28 or lower.
option(SPHEREMESH_BUILD_WHEELS "Define the wheels and extension targets (needs the Debian 13 root for cp313)" ON)
if(NOT SPHEREMESH_BUILD_WHEELS)
  return()
endif()
spheremesh_cached_folder(SPHEREMESH_DEPENDENCY_SOURCES ${PROJECT_SOURCE_DIR}/tools/fetch_debian_sources.sh)
# Python 3.13's headers come from the Debian 13 root (tools/debian_roots.txt: blender13).
spheremesh_cached_folder(SPHEREMESH_DEBIAN13_ROOT ${PROJECT_SOURCE_DIR}/tools/debian_root.sh blender13)

# zig (PyPI's ziglang, in the build-tools venv) as the portable build's compilers and archiver.
set(zig ${SPHEREMESH_BUILD_VENV}/lib/python3.11/site-packages/ziglang/zig)
set(zig_dir ${PROJECT_BINARY_DIR}/zig)
foreach(tool cc c++ ar ranlib)
  set(target_option "")
  if(tool MATCHES "^c")
    set(target_option " -target x86_64-linux-gnu.2.28")
  endif()
  file(WRITE ${zig_dir}/zig-${tool} "#!/bin/sh\nexec '${zig}' ${tool}${target_option} \"$@\"\n")
  file(CHMOD ${zig_dir}/zig-${tool} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE)
endforeach()
file(WRITE ${zig_dir}/toolchain.cmake
  "set(CMAKE_C_COMPILER ${zig_dir}/zig-cc)\nset(CMAKE_CXX_COMPILER ${zig_dir}/zig-c++)\n"
  "set(CMAKE_AR ${zig_dir}/zig-ar CACHE FILEPATH \"\")\nset(CMAKE_RANLIB ${zig_dir}/zig-ranlib CACHE FILEPATH \"\")\n")

# Debian's pythonX.Y/pyconfig.h includes <x86_64-linux-gnu/pythonX.Y/pyconfig.h>: a folder holding
# only that path, so that no other header of the system (or of the root) is ever seen.
set(python_abis cp311 cp313)
set(python_include_cp311 /usr/include)
set(python_include_cp313 ${SPHEREMESH_DEBIAN13_ROOT}/usr/include)
set(portable_python_arguments)
foreach(abi ${python_abis})
  string(REGEX REPLACE "^cp3" "3." version ${abi})
  set(pyconfig ${PROJECT_BINARY_DIR}/pyconfig/${abi})
  file(MAKE_DIRECTORY ${pyconfig}/x86_64-linux-gnu)
  file(CREATE_LINK ${python_include_${abi}}/x86_64-linux-gnu/python${version}
       ${pyconfig}/x86_64-linux-gnu/python${version} SYMBOLIC)
  list(APPEND portable_python_arguments -DSPHEREMESH_PYTHON_INCLUDE_${abi}=${python_include_${abi}}/python${version}
       -DSPHEREMESH_PYCONFIG_${abi}=${pyconfig})
endforeach()
set(nlohmann ${PROJECT_BINARY_DIR}/nlohmann-include)  # the same trick for nlohmann/json.hpp
file(MAKE_DIRECTORY ${nlohmann})
find_path(nlohmann_json_include nlohmann/json.hpp REQUIRED)
file(CREATE_LINK ${nlohmann_json_include}/nlohmann ${nlohmann}/nlohmann SYMBOLIC)

include(ExternalProject)
set(portable_build ${PROJECT_BINARY_DIR}/portable)
string(REPLACE ";" "|" python_abis_argument "${python_abis}")
ExternalProject_Add(portable_modules
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/portable
  BINARY_DIR ${portable_build}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${zig_dir}/toolchain.cmake -DCMAKE_BUILD_TYPE=Release
             -DSPHEREMESH_DEPENDENCY_SOURCES=${SPHEREMESH_DEPENDENCY_SOURCES}
             -DSPHEREMESH_PYBIND11_INCLUDE=${SPHEREMESH_BUILD_VENV}/lib/python3.11/site-packages/pybind11/include -DSPHEREMESH_NLOHMANN_INCLUDE=${nlohmann}
             -DSPHEREMESH_PYTHON_ABIS=${python_abis_argument} ${portable_python_arguments}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  EXCLUDE_FROM_ALL ON)

set(SPHEREMESH_WHEEL_DIR ${PROJECT_BINARY_DIR}/wheels)
set(SPHEREMESH_WHEEL_DIR ${SPHEREMESH_WHEEL_DIR} PARENT_SCOPE)
set(wheel_commands)
foreach(abi ${python_abis})
  string(SUBSTRING ${abi} 2 -1 version)
  list(APPEND wheel_commands COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/build_wheel.py
       ${portable_build}/modules/${abi}/_spheremesh.cpython-${version}-x86_64-linux-gnu.so
       --version ${PROJECT_VERSION} --python-tag ${abi}
       --auditwheel ${SPHEREMESH_BUILD_VENV}/bin/python --output-dir ${SPHEREMESH_WHEEL_DIR})
endforeach()
add_custom_target(wheels ${wheel_commands} DEPENDS portable_modules COMMENT "Packing and checking the wheels")

# The Blender 4.2+ extension (manifest, add-on, wheels), built and validated by Blender's own
# extension tool from the official Blender module, and the legacy zip for Blender 3.x-4.1.
file(STRINGS ${PROJECT_SOURCE_DIR}/tools/official_blenders.txt SPHEREMESH_OFFICIAL_BLENDERS REGEX "^bpy==")
set(SPHEREMESH_OFFICIAL_BLENDERS ${SPHEREMESH_OFFICIAL_BLENDERS} PARENT_SCOPE)  # tests/ runs in each
list(GET SPHEREMESH_OFFICIAL_BLENDERS 0 extension_tool_blender)
spheremesh_cached_folder(extension_tool_venv ${PROJECT_SOURCE_DIR}/tools/cached_venv.sh ${extension_tool_blender})
set(SPHEREMESH_EXTENSION_DIR ${PROJECT_BINARY_DIR}/extension)
set(SPHEREMESH_EXTENSION_DIR ${SPHEREMESH_EXTENSION_DIR} PARENT_SCOPE)  # tests/ installs its zips
file(GLOB_RECURSE SPHEREMESH_EXTENSION_TOOL ${extension_tool_venv}/lib/python3.11/site-packages/bpy/*/blender_ext.py)
add_custom_target(extension
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/package_extension.py
          --addon ${PROJECT_SOURCE_DIR}/addon --manifest ${PROJECT_SOURCE_DIR}/blender_manifest.toml
          --stubs ${CMAKE_CURRENT_SOURCE_DIR}/_spheremesh.pyi --wheels ${SPHEREMESH_WHEEL_DIR}
          --extension-tool ${SPHEREMESH_EXTENSION_TOOL} --output-dir ${SPHEREMESH_EXTENSION_DIR}
  DEPENDS wheels
  COMMENT "Building the extension and the legacy add-on zip in ${SPHEREMESH_EXTENSION_DIR}")
