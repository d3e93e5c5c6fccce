# The Python module `_spheremesh`, built twice from the same sources:
# - for this machine: Debian 12's Python 3.11, linked to the system's libraries, beside the add-on
#   staged in build/blender/addons/sphere_meshes/ (Debian's Blender 3.4, the Python tests);
# - as self-contained manylinux wheels, one per Python ABI that official Blenders embed
#   (`--target wheels`: cp311 for 4.2-5.0, cp313 for 5.1+), for the extension (`--target extension`).

# pybind11 and auditwheel from PyPI, in the build-tools venv that tools/install_dependencies.sh
# makes (Debian 12's pybind11 2.10 predates NumPy 2). Looked up offline: the build never fetches.
file(STRINGS ${PROJECT_SOURCE_DIR}/tools/build_requirements.txt SPHEREMESH_BUILD_REQUIREMENTS)
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/cached_venv.sh --offline ${SPHEREMESH_BUILD_REQUIREMENTS}
                OUTPUT_VARIABLE SPHEREMESH_BUILD_VENV OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_VARIABLE venv_error RESULT_VARIABLE venv_missing)
if(venv_missing)
  message(FATAL_ERROR "${venv_error}")
endif()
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
file(GLOB SPHEREMESH_ADDON_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/addon/*.py)
add_custom_target(sphere_meshes_addon ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/addon ${SPHEREMESH_ADDON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/_spheremesh.pyi ${SPHEREMESH_ADDON_DIR}/
  DEPENDS ${SPHEREMESH_ADDON_FILES}
  COMMENT "Staging the Blender add-on in ${SPHEREMESH_ADDON_DIR}")
add_dependencies(_spheremesh sphere_meshes_addon)

# The wheels. Each module links libstdc++ and libgcc in, their symbols hidden, since GCC 12's
# libstdc++ (GLIBCXX_3.4.30) is newer than manylinux allows and than some Blenders load;
# auditwheel then copies in the C libraries the engine needs (CHOLMOD, METIS, BLAS, LAPACK,
# gfortran, OpenMP) and tags the wheel with the lowest policy it meets.
set(SPHEREMESH_BUILD_VENV ${SPHEREMESH_BUILD_VENV} PARENT_SCOPE)  # tests/ checks the wheels with it
option(SPHEREMESH_BUILD_WHEELS "Define the wheels and extension targets (needs the Debian 13 root for cp313)" ON)
if(NOT SPHEREMESH_BUILD_WHEELS)
  return()
endif()
# Python 3.13's headers come from the Debian 13 root (tools/debian_roots.txt: blender13).
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/debian_root.sh --offline blender13
                OUTPUT_VARIABLE SPHEREMESH_DEBIAN13_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_VARIABLE root_error RESULT_VARIABLE root_missing)
if(root_missing)
  message(FATAL_ERROR "${root_error} (or configure with -DSPHEREMESH_BUILD_WHEELS=OFF)")
endif()
# Debian's python3.13/pyconfig.h includes <x86_64-linux-gnu/python3.13/pyconfig.h>: a folder
# holding only that path, so the root's other headers never shadow this machine's.
set(SPHEREMESH_PYCONFIG313 ${PROJECT_BINARY_DIR}/python313-pyconfig)
file(MAKE_DIRECTORY ${SPHEREMESH_PYCONFIG313}/x86_64-linux-gnu)
file(CREATE_LINK ${SPHEREMESH_DEBIAN13_ROOT}/usr/include/x86_64-linux-gnu/python3.13
     ${SPHEREMESH_PYCONFIG313}/x86_64-linux-gnu/python3.13 SYMBOLIC)

set(SPHEREMESH_WHEEL_DIR ${PROJECT_BINARY_DIR}/wheels)
set(SPHEREMESH_WHEEL_DIR ${SPHEREMESH_WHEEL_DIR} PARENT_SCOPE)
set(SPHEREMESH_WHEEL_STAMPS)
function(spheremesh_add_wheel python_tag)
  set(module _spheremesh_${python_tag})
  string(SUBSTRING ${python_tag} 2 -1 abi)
  add_library(${module} MODULE EXCLUDE_FROM_ALL ${SPHEREMESH_BINDING_SOURCES})
  target_include_directories(${module} SYSTEM PRIVATE ${ARGN})
  target_link_libraries(${module} PRIVATE spheremesh_core pybind11::headers)
  set_target_properties(${module} PROPERTIES
    PREFIX "" OUTPUT_NAME _spheremesh SUFFIX ".cpython-${abi}-x86_64-linux-gnu.so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/wheel_modules/${python_tag})
  target_link_options(${module} PRIVATE -static-libstdc++ -static-libgcc -Wl,--exclude-libs,ALL -s)
  set(stamp ${SPHEREMESH_WHEEL_DIR}/.${python_tag}.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/build_wheel.py $<TARGET_FILE:${module}>
            --version ${PROJECT_VERSION} --python-tag ${python_tag}
            --auditwheel ${SPHEREMESH_BUILD_VENV}/bin/python --output-dir ${SPHEREMESH_WHEEL_DIR}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${module} ${PROJECT_SOURCE_DIR}/tools/build_wheel.py
    COMMENT "Packing and repairing the ${python_tag} wheel")
  set(SPHEREMESH_WHEEL_STAMPS ${SPHEREMESH_WHEEL_STAMPS} ${stamp} PARENT_SCOPE)
endfunction()
spheremesh_add_wheel(cp311 /usr/include/python3.11)
spheremesh_add_wheel(cp313 ${SPHEREMESH_DEBIAN13_ROOT}/usr/include/python3.13 ${SPHEREMESH_PYCONFIG313})
add_custom_target(wheels DEPENDS ${SPHEREMESH_WHEEL_STAMPS})

# The Blender 4.2+ extension (manifest, add-on, wheels), built and validated by Blender's own
# extension tool from the official Blender module, and the legacy zip for Blender 3.x-4.1.
file(STRINGS ${PROJECT_SOURCE_DIR}/tools/official_blenders.txt SPHEREMESH_OFFICIAL_BLENDERS REGEX "^bpy==")
set(SPHEREMESH_OFFICIAL_BLENDERS ${SPHEREMESH_OFFICIAL_BLENDERS} PARENT_SCOPE)  # tests/ runs in each
list(GET SPHEREMESH_OFFICIAL_BLENDERS 0 SPHEREMESH_EXTENSION_TOOL_BLENDER)
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/cached_venv.sh --offline ${SPHEREMESH_EXTENSION_TOOL_BLENDER}
                OUTPUT_VARIABLE SPHEREMESH_EXTENSION_TOOL_VENV OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_VARIABLE venv_error RESULT_VARIABLE venv_missing)
if(venv_missing)
  message(FATAL_ERROR "${venv_error} (or configure with -DSPHEREMESH_BUILD_WHEELS=OFF)")
endif()
file(GLOB_RECURSE SPHEREMESH_EXTENSION_TOOL ${SPHEREMESH_EXTENSION_TOOL_VENV}/lib/python3.11/site-packages/bpy/*/blender_ext.py)
set(SPHEREMESH_EXTENSION_DIR ${PROJECT_BINARY_DIR}/extension)
set(SPHEREMESH_EXTENSION_STAMP ${SPHEREMESH_EXTENSION_DIR}/.stamp)
add_custom_command(OUTPUT ${SPHEREMESH_EXTENSION_STAMP}
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/package_extension.py
          --addon ${PROJECT_SOURCE_DIR}/addon --manifest ${PROJECT_SOURCE_DIR}/blender_manifest.toml
          --stubs ${CMAKE_CURRENT_SOURCE_DIR}/_spheremesh.pyi --wheels ${SPHEREMESH_WHEEL_DIR}
          --extension-tool ${SPHEREMESH_EXTENSION_TOOL} --output-dir ${SPHEREMESH_EXTENSION_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${SPHEREMESH_EXTENSION_STAMP}
  DEPENDS ${SPHEREMESH_WHEEL_STAMPS} ${SPHEREMESH_ADDON_FILES} ${PROJECT_SOURCE_DIR}/blender_manifest.toml
          ${PROJECT_SOURCE_DIR}/tools/package_extension.py
  COMMENT "Building the extension and the legacy add-on zip in ${SPHEREMESH_EXTENSION_DIR}")
add_custom_target(extension DEPENDS ${SPHEREMESH_EXTENSION_STAMP})
