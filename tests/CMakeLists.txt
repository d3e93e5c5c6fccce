# Every test registers itself: the C++ files in native/ are globbed into one GoogleTest binary,
# the Python files in addon/ run in headless Blender, the CLI scripts in cli/ run as they are.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SPHEREMESH_NATIVE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/*.cpp)
add_executable(spheremesh_tests ${SPHEREMESH_NATIVE_TESTS})
find_package(OpenMP REQUIRED)  # tests of what happens inside parallel regions
target_link_libraries(spheremesh_tests PRIVATE spheremesh_core GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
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

# The add-on's headless tests: every tests/addon/test_*.py runs in every Blender of the matrix
# below, as addon[<blender>]/<test>. A Blender that is missing gets a test that fails and says
# so: the matrix never passes by leaving one out. tools/run_tests.sh lists what ran.
file(GLOB SPHEREMESH_ADDON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/addon/test_*.py)
set(SPHEREMESH_EXTENSION_ZIP ${SPHEREMESH_EXTENSION_DIR}/sphere_meshes-${PROJECT_VERSION}-linux_x64.zip)
set(SPHEREMESH_RUN_INSTALLED ${CMAKE_CURRENT_SOURCE_DIR}/addon/run_installed.py)

# The command that runs a test script follows the row's name: @TEST@ stands for the script's
# path, @TEST_IN_SOURCE@ for its path inside the source tree.
function(spheremesh_addon_tests blender)
  foreach(test_script ${SPHEREMESH_ADDON_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    file(RELATIVE_PATH test_in_source ${PROJECT_SOURCE_DIR} ${test_script})
    string(REPLACE "@TEST@" ${test_script} command "${ARGN}")
    string(REPLACE "@TEST_IN_SOURCE@" ${test_in_source} command "${command}")
    add_test(NAME addon[${blender}]/${test_name} COMMAND ${command})
    set_tests_properties(addon[${blender}]/${test_name} PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

function(spheremesh_missing_blender blender reason)
  add_test(NAME addon[${blender}]/missing COMMAND ${CMAKE_COMMAND} -E echo "${blender}: ${reason}")
  set_tests_properties(addon[${blender}]/missing PROPERTIES WILL_FAIL ON)
endfunction()

if(SPHEREMESH_BUILD_PYTHON AND SPHEREMESH_BUILD_WHEELS)
  # a) Debian's own Blender (3.4 on Debian 12), the legacy zip installed from Preferences.
  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    spheremesh_addon_tests(debian-blender /usr/bin/python3 ${SPHEREMESH_RUN_INSTALLED} --blender ${BLENDER_EXECUTABLE}
                           --legacy ${SPHEREMESH_EXTENSION_DIR}/sphere_meshes-legacy-${PROJECT_VERSION}.zip @TEST@)
  else()
    spheremesh_missing_blender(debian-blender "no blender on PATH: run tools/install_dependencies.sh")
  endif()
  # b, c) Official Blenders (PyPI's bpy), the extension zip installed into a fresh repository.
  foreach(requirement ${SPHEREMESH_OFFICIAL_BLENDERS})
    string(REPLACE "bpy==" "official-" blender ${requirement})
    execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/tools/cached_venv.sh --offline ${requirement}
                    OUTPUT_VARIABLE venv OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_VARIABLE why RESULT_VARIABLE missing)
    if(missing)
      spheremesh_missing_blender(${blender} "${why}")
    else()
      spheremesh_addon_tests(${blender} ${venv}/bin/python ${SPHEREMESH_RUN_INSTALLED}
                             --extension ${SPHEREMESH_EXTENSION_ZIP} @TEST@)
    endif()
  endforeach()
  # c) Debian 13's Blender 4.3 on Python 3.13 and NumPy 2 (the cp313 wheel), in its root, where
  # the source and build folders are bound at /spheremesh and /spheremesh-build.
  set(in_root ${PROJECT_SOURCE_DIR}/tools/in_debian_root.sh)
  set(binds --bind ${PROJECT_SOURCE_DIR}:/spheremesh --bind ${PROJECT_BINARY_DIR}:/spheremesh-build --)
  file(RELATIVE_PATH zip_in_build ${PROJECT_BINARY_DIR} ${SPHEREMESH_EXTENSION_ZIP})
  file(RELATIVE_PATH runner_in_source ${PROJECT_SOURCE_DIR} ${SPHEREMESH_RUN_INSTALLED})
  spheremesh_addon_tests(debian13-blender bash ${in_root} blender13 ${binds} python3 /spheremesh/${runner_in_source}
                         --blender /usr/bin/blender --extension /spheremesh-build/${zip_in_build}
                         /spheremesh/@TEST_IN_SOURCE@)
  # d) The wheels on clean machines (Debian minbase roots with python3 and python3-numpy only).
  foreach(pair clean12:cp311 clean13:cp313)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 root)
    list(GET pair 1 python_tag)
    add_test(NAME wheel[${python_tag}]/clean_machine
      COMMAND bash ${in_root} ${root} ${binds} python3 /spheremesh/tests/wheels/check_clean_machine.py
              /spheremesh-build/wheels ${python_tag} /spheremesh/data/elephant.off)
  endforeach()
  # Every wheel names a manylinux policy and needs nothing outside it.
  add_test(NAME wheel/manylinux_policy
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/wheels/check_policy.py ${SPHEREMESH_BUILD_VENV}/bin/python
            ${SPHEREMESH_WHEEL_DIR} ${PROJECT_VERSION})
endif()

# The add-on's Blender-free package (addon/core/): every tests/addon_core/test_*.py under plain
# pytest in Debian's Python, as addon_core/<test>; no Blender and no native module.
file(GLOB SPHEREMESH_ADDON_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/addon_core/test_*.py)
foreach(test_script ${SPHEREMESH_ADDON_CORE_TESTS})
  get_filename_component(test_name ${test_script} NAME_WE)
  add_test(NAME addon_core/${test_name}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_script})
endforeach()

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
