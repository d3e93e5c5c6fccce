# The Python module `_spheremesh`, built against Debian's Python 3.11 (Blender 3.4 runs on it),
# and the Blender add-on staged in build/blender/addons/sphere_meshes/ (CONTRACT.md).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3.11)
  set(Python_EXECUTABLE /usr/bin/python3.11)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(SPHEREMESH_ADDON_DIR ${PROJECT_BINARY_DIR}/blender/addons/sphere_meshes)

file(GLOB SPHEREMESH_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_spheremesh ${SPHEREMESH_BINDING_SOURCES})
target_link_libraries(_spheremesh PRIVATE spheremesh_core)
set_target_properties(_spheremesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SPHEREMESH_ADDON_DIR})

# Copy the add-on's Python package (and the extension manifest) next to the module on every build.
file(GLOB_RECURSE SPHEREMESH_ADDON_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/addon/*.py ${PROJECT_SOURCE_DIR}/addon/*.pyi)
add_custom_target(sphere_meshes_addon ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/addon ${SPHEREMESH_ADDON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/blender_manifest.toml ${SPHEREMESH_ADDON_DIR}/
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/_spheremesh.pyi ${SPHEREMESH_ADDON_DIR}/
  DEPENDS ${SPHEREMESH_ADDON_FILES} ${PROJECT_SOURCE_DIR}/blender_manifest.toml
  COMMENT "Staging the Blender add-on in ${SPHEREMESH_ADDON_DIR}")
add_dependencies(_spheremesh sphere_meshes_addon)

# `cmake --build build --target sphere_meshes_zip` packs the staged add-on for Preferences →
# Install (Blender 3.4, a legacy add-on) and Install from Disk (4.2+, an extension: the
# manifest is inside). Compiled caches are left out.
set(SPHEREMESH_ADDON_ZIP ${PROJECT_BINARY_DIR}/sphere_meshes-${PROJECT_VERSION}.zip)
add_custom_target(sphere_meshes_zip
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SPHEREMESH_ADDON_DIR}/__pycache__
  COMMAND ${CMAKE_COMMAND} -E tar cf ${SPHEREMESH_ADDON_ZIP} --format=zip sphere_meshes
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/blender/addons
  DEPENDS _spheremesh
  COMMENT "Packing the add-on into ${SPHEREMESH_ADDON_ZIP}")
