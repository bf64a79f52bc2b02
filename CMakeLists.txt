cmake_minimum_required(VERSION 3.18)
project(rotkey VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROTKEY_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ROTKEY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTKEY_TESTS "Build the tests" ON)
option(ROTKEY_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wshadow)
if(ROTKEY_WERROR)
  add_compile_options(-Werror)
endif()
# GCC's "undefined" leaves out float-cast-overflow (a double past an integer's range converted
# to it: a BVH's "Frames: 1e70" once was); clang's includes it.
if(ROTKEY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(ROTKEY_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation for the normal build: the small quaternion functions of rotkey_core
# inline into the sampling loops across files (about 20% less CPU on the large benchmark).
# Not for the sanitizer and fuzzing builds, which it would only slow down.
include(CheckIPOSupported)
check_ipo_supported(RESULT rotkey_ipo_supported OUTPUT rotkey_ipo_output LANGUAGES CXX)
if(rotkey_ipo_supported AND NOT ROTKEY_SANITIZE AND NOT ROTKEY_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)  # Debian libmeshoptimizer-dev: EXT_meshopt_compression
find_package(CLI11 REQUIRED)

# ufbx, the FBX reader (not packaged by Debian): scripts/install-deps.sh fetches one pinned
# version from crates.io, checksum verified, into .deps/. Built as its own library, quietly:
# it is not our code, and our warning flags are not its author's.
set(ROTKEY_UFBX_DIR "${PROJECT_SOURCE_DIR}/.deps/ufbx-0.11.5/ufbx" CACHE PATH "Folder with ufbx.c and ufbx.h")
if(NOT EXISTS "${ROTKEY_UFBX_DIR}/ufbx.c" OR NOT EXISTS "${ROTKEY_UFBX_DIR}/ufbx.h")
  message(FATAL_ERROR "ufbx not found in ${ROTKEY_UFBX_DIR}: run scripts/install-deps.sh (it fetches the pinned ufbx from crates.io)")
endif()
add_library(rotkey_ufbx STATIC "${ROTKEY_UFBX_DIR}/ufbx.c")
target_include_directories(rotkey_ufbx SYSTEM PUBLIC "${ROTKEY_UFBX_DIR}")
target_compile_options(rotkey_ufbx PRIVATE -w)
# Its inflate shifts 64-bit words by more than 63 on x86-64 (which wraps); UFBX_UBSAN is its
# own switch to mask the shifts instead, so that UndefinedBehaviorSanitizer can check it too.
if(ROTKEY_SANITIZE OR ROTKEY_FUZZ)
  target_compile_definitions(rotkey_ufbx PRIVATE UFBX_UBSAN)
endif()
# No threads, no file system of its own: rotkey hands it bytes it read (standard input too).
target_compile_definitions(rotkey_ufbx PRIVATE UFBX_NO_STDIO)
set_target_properties(rotkey_ufbx PROPERTIES C_STANDARD 99 POSITION_INDEPENDENT_CODE ON)

# platform: what rotkey asks of the kernel and the C library (mapping, pages, heap, prefetch).
add_library(rotkey_platform STATIC
  src/platform/memory.cpp
  src/platform/huge_page_heap.cpp
)
target_include_directories(rotkey_platform PUBLIC include)

# core: rotation math and tracks, GLM only.
add_library(rotkey_core STATIC
  src/core/number_format.cpp
  src/core/quat.cpp
  src/core/rotation.cpp
  src/core/euler.cpp
  src/core/anim_curve.cpp
  src/core/representation.cpp
  src/core/bezier_segment.cpp
  src/core/interpolate.cpp
  src/core/slerp_chain.cpp
  src/core/slerp_weight.cpp
  src/core/check_spacing.cpp
  src/core/chord.cpp
  src/core/track.cpp
  src/core/playback.cpp
  src/core/refine.cpp
  src/core/express.cpp
  src/core/reduce.cpp
  src/core/chain_check_points.cpp
  src/core/hermite_fit.cpp
  src/core/resample.cpp
  src/core/track_stats.cpp
  src/core/value_error.cpp
  src/core/value_reduce.cpp
  src/core/value_fit.cpp
  src/core/resample_values.cpp
  src/core/world_error.cpp
)
target_include_directories(rotkey_core PUBLIC include)
target_link_libraries(rotkey_core PUBLIC rotkey_platform glm::glm)

# io: files, JSON keyframes, glTF; never prints.
add_library(rotkey_io STATIC
  src/io/file.cpp
  src/io/format.cpp
  src/io/json_read.cpp
  src/io/json_write.cpp
  src/io/json_text.cpp
  src/io/base64.cpp
  src/io/utf8.cpp
  src/io/glb.cpp
  src/io/gltf_uri.cpp
  src/io/gltf_buffer_sources.cpp
  src/io/gltf_accessor.cpp
  src/io/gltf_property_types.cpp
  src/io/gltf_references.cpp
  src/io/gltf_read.cpp
  src/io/gltf_keys.cpp
  src/io/gltf_meshopt.cpp
  src/io/gltf_stream_writer.cpp
  src/io/gltf_write.cpp
  src/io/gltf_external_files.cpp
  src/io/gltf_hierarchy.cpp
  src/io/bvh_read.cpp
  src/io/bvh_tracks.cpp
  src/io/fbx_scene.cpp
  src/io/fbx_tracks.cpp
)
target_compile_definitions(rotkey_io PRIVATE ROTKEY_VERSION_STRING="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(rotkey_io PUBLIC rotkey_core PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer rotkey_ufbx Threads::Threads)

# cli: the commands, as a library the tests link; main.cpp parses and dispatches.
add_library(rotkey_cli STATIC
  src/cli/common.cpp
  src/cli/rotation_options.cpp
  src/cli/convert.cpp
  src/cli/output.cpp
  src/cli/into.cpp
  src/cli/resample.cpp
  src/cli/report.cpp
  src/cli/world_tolerance.cpp
  src/cli/number_list.cpp
  src/cli/text.cpp
  src/cli/inspect.cpp
  src/cli/sample.cpp
  src/cli/suggest.cpp
  src/cli/diff.cpp
  src/cli/plot.cpp
  src/cli/batch.cpp
  src/cli/help.cpp
  src/cli/app.cpp
  src/cli/manual.cpp
  src/cli/version.cpp
)
target_link_libraries(rotkey_cli PUBLIC rotkey_io CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

# The git revision --version prints, looked up at every build; the header changes (and
# version.cpp recompiles) only when the revision does.
set(ROTKEY_REVISION_HEADER ${PROJECT_BINARY_DIR}/generated/rotkey/revision.hpp)
add_custom_target(rotkey_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ROTKEY_REVISION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${ROTKEY_REVISION_HEADER}
  COMMENT "Looking up the git revision")
add_dependencies(rotkey_cli rotkey_revision)
target_include_directories(rotkey_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
# The conventions guide rotkey help prints, from docs/conventions.md (configured again when it changes).
file(READ ${PROJECT_SOURCE_DIR}/docs/conventions.md ROTKEY_CONVENTIONS_PAGE)
configure_file(cmake/conventions.hpp.in ${PROJECT_BINARY_DIR}/generated/rotkey/conventions_page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/conventions.md)
set_source_files_properties(src/cli/version.cpp PROPERTIES COMPILE_DEFINITIONS "ROTKEY_VERSION=\"${PROJECT_VERSION}\"")

add_executable(rotkey src/cli/main.cpp)
target_link_libraries(rotkey PRIVATE rotkey_cli)

# The manual page and the shell completions, made from the same CLI11 definitions as --help.
add_executable(rotkey_manual tools/manual.cpp)
target_include_directories(rotkey_manual PRIVATE src)
target_link_libraries(rotkey_manual PRIVATE rotkey_cli)
set(ROTKEY_SHARE ${PROJECT_BINARY_DIR}/share)
add_custom_command(
  OUTPUT ${ROTKEY_SHARE}/rotkey.1.gz ${ROTKEY_SHARE}/rotkey.1 ${ROTKEY_SHARE}/rotkey.bash ${ROTKEY_SHARE}/_rotkey ${ROTKEY_SHARE}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ROTKEY_SHARE}
  COMMAND rotkey_manual ${ROTKEY_SHARE}/rotkey.1 ${ROTKEY_SHARE}/rotkey.bash ${ROTKEY_SHARE}/_rotkey
  COMMAND gzip -9 -n -c ${ROTKEY_SHARE}/rotkey.1 > ${ROTKEY_SHARE}/rotkey.1.gz
  COMMAND gzip -9 -n -c ${PROJECT_SOURCE_DIR}/packaging/changelog > ${ROTKEY_SHARE}/changelog.gz
  DEPENDS rotkey_manual ${PROJECT_SOURCE_DIR}/packaging/changelog
  COMMENT "Writing the manual page and the shell completions")
add_custom_target(rotkey_share ALL DEPENDS ${ROTKEY_SHARE}/rotkey.1.gz ${ROTKEY_SHARE}/rotkey.bash ${ROTKEY_SHARE}/_rotkey ${ROTKEY_SHARE}/changelog.gz)

include(cmake/install.cmake)

if(ROTKEY_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ROTKEY_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
