# libFuzzer targets, one per input surface; built with -DSPHEREMESH_BUILD_FUZZERS=ON (Clang),
# which also puts ASan, UBSan and coverage into the engine. tools/run_fuzzers.sh builds and runs
# them on their seed corpora (corpus/<target>/).
function(spheremesh_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE spheremesh_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARGN})
  # The readers' byte entry points are internal (native/src/io/mesh_reading.h).
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/native/src)
  list(APPEND SPHEREMESH_FUZZERS fuzz_${name})
  set(SPHEREMESH_FUZZERS ${SPHEREMESH_FUZZERS} PARENT_SCOPE)
endfunction()

foreach(format off ply stl obj)
  spheremesh_fuzzer(${format}_reader mesh_reader_fuzzer.cpp SPHEREMESH_FUZZ_READER=read_${format})
endforeach()
spheremesh_fuzzer(sphere_mesh_json sphere_mesh_json_fuzzer.cpp)
spheremesh_fuzzer(hierarchy_bytes hierarchy_bytes_fuzzer.cpp)
spheremesh_fuzzer(hierarchy_mesh hierarchy_mesh_fuzzer.cpp)
add_custom_target(fuzzers DEPENDS ${SPHEREMESH_FUZZERS})

# Writes valid hierarchies for corpus/hierarchy_bytes/ (run by hand when the format changes).
add_executable(write_hierarchy_seeds write_hierarchy_seeds.cpp)
target_link_libraries(write_hierarchy_seeds PRIVATE spheremesh_core)
