# libFuzzer targets (clang only): scripts/fuzz.sh builds and runs them.
foreach(target IN ITEMS fuzz_json_keyframes fuzz_resample fuzz_gltf fuzz_bvh fuzz_fbx)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rotkey_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
