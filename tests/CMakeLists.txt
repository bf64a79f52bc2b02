find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(rotkey_unit_tests
  unit/test_quat.cpp
  unit/test_rotation.cpp
  unit/test_euler.cpp
  unit/test_representation.cpp
  unit/test_interpolate.cpp
  unit/test_slerp_chain.cpp
  unit/test_slerp_weight.cpp
  unit/test_chord.cpp
  unit/test_chain_check_points.cpp
  unit/test_playback.cpp
  unit/test_anim_curve.cpp
  unit/test_json.cpp
  unit/test_gltf_member_types.cpp
  unit/test_resample.cpp
  unit/test_shared_bytes.cpp
  unit/test_pending_outputs.cpp
  unit/test_gltf_stream_writer.cpp
  unit/test_utf8.cpp
  unit/test_world_error.cpp
)
# For the headers inside src/ ("cli/output.hpp", "io/utf8.hpp").
target_include_directories(rotkey_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotkey_unit_tests PRIVATE rotkey_cli GTest::gtest_main)
target_compile_definitions(rotkey_unit_tests PRIVATE ROTKEY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rotkey_unit_tests DISCOVERY_MODE PRE_TEST)

# Command-line and oracle tests run the built executable; ROTKEY names it.
set(ROTKEY_TEST_ENV "ROTKEY=$<TARGET_FILE:rotkey>;ROTKEY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(script IN ITEMS cli/test_cli_convert.py cli/test_output_safety.py cli/test_no_aliases.py cli/test_names_and_messages.py cli/test_bad_corpus.py cli/test_resample.py cli/test_tools.py cli/test_schema.py cli/test_huge_page_heap.py cli/test_meshopt.py cli/test_quantize.py cli/test_world_tolerance.py cli/test_conventions.py cli/test_cubicspline.py oracle/test_scipy_oracle.py gltf/test_gltf_roundtrip.py gltf/test_gltf_features.py gltf/test_gltf_errors.py bvh/test_bvh.py fbx/test_fbx.py)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ROTKEY_TEST_ENV}")
endforeach()

# The benchmark's smallest size, once: the driver and generator keep working (no timings checked).
add_test(NAME bench_smoke COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/run.py --sizes small --runs 1
         --work ${CMAKE_CURRENT_BINARY_DIR}/bench --rotkey $<TARGET_FILE:rotkey>)

# The installation and the Debian package, from this build.
add_test(NAME test_install COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.py)
set_tests_properties(test_install PROPERTIES ENVIRONMENT "${ROTKEY_TEST_ENV};ROTKEY_BUILD_DIR=${PROJECT_BINARY_DIR};ROTKEY_SANITIZE=${ROTKEY_SANITIZE}")
