# Every test registers itself: the C++ files in native/ are globbed into one GoogleTest binary,
# the Python files in addon/ run in headless Blender, the CLI scripts in cli/ run as they are.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SPHEREMESH_NATIVE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/*.cpp)
add_executable(spheremesh_tests ${SPHEREMESH_NATIVE_TESTS})
target_link_libraries(spheremesh_tests PRIVATE spheremesh_core GTest::gtest GTest::gtest_main)
# The library's private kernels (native/src/leaf_kernels.h) are tested against their definitions.
target_include_directories(spheremesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/native/src)
target_compile_definitions(spheremesh_tests PRIVATE
  SPHEREMESH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SPHEREMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Real meshes are fetched by tools/fetch_meshes.py into a cache outside the tree; tests that
# need them skip with a message when the cache is absent (the fixture below fills it first).
gtest_discover_tests(spheremesh_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED real_meshes ENVIRONMENT "SPHEREMESH_MESH_DIR=${SPHEREMESH_MESH_DIR}")

add_test(NAME fetch_real_meshes
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fetch_meshes.py --dir ${SPHEREMESH_MESH_DIR})
set_tests_properties(fetch_real_meshes PROPERTIES FIXTURES_SETUP real_meshes)

# The add-on's headless tests: every tests/addon/test_*.py runs in `blender -b` with the staged
# add-on enabled (added by the add-on's owner; skipped when Blender or the module is not built).
find_program(BLENDER_EXECUTABLE blender)
if(SPHEREMESH_BUILD_PYTHON AND BLENDER_EXECUTABLE)
  file(GLOB SPHEREMESH_ADDON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/addon/test_*.py)
  foreach(test_script ${SPHEREMESH_ADDON_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME addon_${test_name}
      COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --addons sphere_meshes
              --python-exit-code 1 --python ${test_script})
    set_tests_properties(addon_${test_name} PROPERTIES
      ENVIRONMENT "BLENDER_USER_SCRIPTS=${PROJECT_BINARY_DIR}/blender;SPHEREMESH_MESH_DIR=${SPHEREMESH_MESH_DIR}"
      TIMEOUT 300)
  endforeach()
endif()

# The Python module's own tests: every tests/python/test_*.py runs in the interpreter the module
# is built for, importing it from the staged add-on.
if(SPHEREMESH_BUILD_PYTHON)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)  # the one bindings/ found
  file(GLOB SPHEREMESH_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_script ${SPHEREMESH_PYTHON_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python_EXECUTABLE} ${test_script} $<TARGET_FILE_DIR:_spheremesh>)
  endforeach()
endif()

# The command line's contract, run against the built binary.
add_test(NAME cli_contract
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:spheremesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES TIMEOUT 300)
