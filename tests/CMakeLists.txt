# Every test is listed here. The C++ unit tests need nothing outside the tree; the real-mesh suite
# needs the meshes tools/fetch_meshes.py caches; the add-on's scripts run in headless Blender; the
# CLI script runs as it is.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(OpenMP REQUIRED)  # tests of what happens inside parallel regions

function(spheremesh_test_binary name)
  list(TRANSFORM ARGN PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/native/)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE spheremesh_core GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
  # The library's private parts (native/src: kernels, CPU features) are tested too.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/native/src)
  target_compile_definitions(${name} PRIVATE
    SPHEREMESH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SPHEREMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

spheremesh_test_binary(spheremesh_unit_tests
  test_approximation_error.cpp test_boundary_mesh.cpp test_decimation.cpp test_decimation_queues.cpp
  test_deformation.cpp test_frame_invariance.cpp test_golden_outputs.cpp test_hierarchy_file.cpp
  test_hierarchy_refit.cpp test_leaf_kernels.cpp test_level_refinement.cpp test_mesh_io.cpp
  test_mesh_preparation.cpp test_option_limits.cpp test_parallel_exceptions.cpp
  test_qem_simplification.cpp test_random_soups.cpp test_skinning_weights.cpp test_sphere_fit.cpp
  test_sphere_mesh_distance.cpp test_sphere_mesh_json.cpp)
gtest_discover_tests(spheremesh_unit_tests DISCOVERY_TIMEOUT 60 TEST_FILTER -GoldenOutputs.*)

# The pinned outputs, for every kernel build and for 1 and 2 threads: each must give the same
# bits. A kernel build the processor lacks is reported as skipped.
foreach(kernels baseline avx2 avx512)
  foreach(threads 1 2)
    add_test(NAME golden_outputs[${kernels},${threads}_threads]
      COMMAND spheremesh_unit_tests --gtest_filter=GoldenOutputs.*)
    set_tests_properties(golden_outputs[${kernels},${threads}_threads] PROPERTIES
      ENVIRONMENT "SPHEREMESH_KERNELS=${kernels};OMP_NUM_THREADS=${threads}"
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
endforeach()

# Real meshes are fetched by tools/fetch_meshes.py into a cache outside the tree; the fixture
# below fills it first, and a test whose mesh is absent skips with a message.
spheremesh_test_binary(spheremesh_real_mesh_tests
  test_last_fit_real_meshes.cpp test_measurement_real_meshes.cpp test_real_meshes.cpp
  test_skinning_real_meshes.cpp)
gtest_discover_tests(spheremesh_real_mesh_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED real_meshes ENVIRONMENT "SPHEREMESH_MESH_DIR=${SPHEREMESH_MESH_DIR}")

add_test(NAME fetch_real_meshes
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fetch_meshes.py --dir ${SPHEREMESH_MESH_DIR})
set_tests_properties(fetch_real_meshes PROPERTIES FIXTURES_SETUP real_meshes)

# The add-on's headless tests: every tests/addon/test_*.py runs in every Blender of the matrix
# below, as addon[<blender>]/<test>. A Blender that is missing gets a test that fails and says
# so: the matrix never passes by leaving one out. tools/run_tests.sh lists what ran.
set(SPHEREMESH_ADDON_TESTS test_bad_inputs test_display test_export test_levels test_modifiers
    test_object_transform test_rig test_scene_changes test_session)
list(TRANSFORM SPHEREMESH_ADDON_TESTS REPLACE "(.+)" "${CMAKE_CURRENT_SOURCE_DIR}/addon/\\1.py")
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
foreach(test_name test_display_geometry test_modifier_stack test_names test_output_files test_topology
                  test_validation test_vertex_weights)
  add_test(NAME addon_core/${test_name}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/addon_core/${test_name}.py)
endforeach()

# The Python module's own tests: every tests/python/test_*.py runs in the interpreter the module
# is built for, importing it from the staged add-on.
if(SPHEREMESH_BUILD_PYTHON)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)  # the one bindings/ found
  foreach(test_name test_degenerate_entry_points test_degenerate_rig test_geometry_bindings
                    test_index_arrays test_level_bindings test_native_locator)
    add_test(NAME python_${test_name}
      COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/${test_name}.py $<TARGET_FILE_DIR:_spheremesh>)
  endforeach()
endif()

# The engine's folders include only what docs/design.md ("Reading the engine") allows.
add_test(NAME engine_layers
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_engine_layers.py ${PROJECT_SOURCE_DIR})

# The command line's contract, run against the built binary.
add_test(NAME cli_contract
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:spheremesh> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES TIMEOUT 300)
