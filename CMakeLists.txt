cmake_minimum_required(VERSION 3.25)
project(uavtrack VERSION 0.1 LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------
# Options
option(UAVTRACK_WERROR "Treat warnings as errors" OFF)
option(UAVTRACK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(UAVTRACK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(UAVTRACK_TESTS "Build the tests" ON)
option(UAVTRACK_BENCH "Build the benchmarks" ON)
# Unity builds: the TUs of a target compiled in batches, so the headers every file includes
# (nlohmann::json, Eigen, gtest) are parsed and their inline code generated once per batch, not
# once per file: 3.5x less compiler CPU on tests/track (docs/perf.md, "Build time").
option(UAVTRACK_UNITY "Compile each target's sources in unity batches" ON)
if(UAVTRACK_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
  # GCC takes the sources a unity file includes for headers, and then warns about their
  # anonymous-namespace types used by their own classes: true of every .cpp, never a problem.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-subobject-linkage)
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache when installed (scripts/install-deps installs it): a rebuild after a branch switch, or a
# second build tree (ASan, fuzz) of unchanged sources, costs a cache lookup instead of a compile.
find_program(UAVTRACK_CCACHE ccache)
if(UAVTRACK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${UAVTRACK_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${UAVTRACK_CCACHE})
endif()

# No native-architecture or AVX flags here: Debian's PCL is built for baseline x86-64 and Eigen objects
# crossing into it must keep its alignment. Hot kernels use function multiversioning instead.
# -ffp-contract=off keeps float results identical across those versions (no FMA contraction).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(UAVTRACK_WERROR)
  add_compile_options(-Werror)
endif()
if(UAVTRACK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(UAVTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------------
# Dependencies (installed by scripts/install-deps)
find_package(Eigen3 REQUIRED NO_MODULE)
# Always with COMPONENTS: a bare find_package(PCL) drags in VTK.
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree octree search filters)
find_package(octomap REQUIRED)
# Header-only Boost.Math: the Brent minimiser of the authors' covariance intersection.
find_package(Boost 1.74 REQUIRED)
find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# OpenCV's CMake config ships only in the meta package libopencv-dev (which pulls in VTK and
# much more); the two modules the plot layer needs are found directly. Not imgcodecs: it links
# GDAL and ~120 more libraries (0.15 s of start-up for every process); PNGs go through libpng.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(uavtrack_opencv_deps INTERFACE)
target_include_directories(uavtrack_opencv_deps SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
foreach(module core imgproc)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(uavtrack_opencv_deps INTERFACE ${OPENCV_${module}_LIBRARY})
endforeach()
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(Threads REQUIRED)

# ROS 1 bag reading through Debian's librosbag-storage (no ROS runtime). Debian's packaging pulls
# ROS 2 helpers' headers in, hence the extra include directories.
add_library(uavtrack_rosbag_deps INTERFACE)
target_include_directories(uavtrack_rosbag_deps SYSTEM INTERFACE
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
  /usr/include/ament_index_cpp)
target_link_libraries(uavtrack_rosbag_deps INTERFACE
  rosbag_storage roscpp_serialization rostime cpp_common console_bridge class_loader rcpputils
  rcutils ament_index_cpp boost_filesystem roslz4 bz2)

# PCL's exported flags: definitions and includes only (never its compile options).
add_library(uavtrack_pcl_deps INTERFACE)
target_include_directories(uavtrack_pcl_deps SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(uavtrack_pcl_deps INTERFACE ${PCL_LIBRARIES})

# ---------------------------------------------------------------------------------------------
# Layers: one static library each; a layer links (and includes) only the layers it names here.
#   core -> io -> sim -> search -> track -> eval -> engine -> report -> cli
#   core -> plot -> report;  io, plot -> perf -> cli
# core (errors, order statistics) is below everything; plot and perf never reach engine, and the
# bench binary links engine only, so OpenCV's imgcodecs stays out of it.
set(UAVTRACK_SOURCE_DIR_DEFINE UAVTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(uavtrack_layer layer)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(NOT sources)  # a header-only layer
    add_library(uavtrack_${layer} INTERFACE)
    target_include_directories(uavtrack_${layer} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(uavtrack_${layer} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(uavtrack_${layer} STATIC ${sources})
  target_include_directories(uavtrack_${layer} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                               PRIVATE ${PROJECT_SOURCE_DIR}/src/${layer})
  target_compile_definitions(uavtrack_${layer} PRIVATE ${UAVTRACK_SOURCE_DIR_DEFINE})
  target_link_libraries(uavtrack_${layer} PUBLIC ${ARG_DEPS})
endfunction()

# Function-multiversioned kernels (target_clones) stay in translation units of their own: an
# inline function instantiated inside an AVX clone must never become the one the linker keeps.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/search/kernel.cpp
                            ${PROJECT_SOURCE_DIR}/src/io/scan_checks.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

uavtrack_layer(core)
uavtrack_layer(io DEPS uavtrack_core Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::XXHASH
                      Threads::Threads)
uavtrack_layer(sim DEPS uavtrack_io TBB::tbb)
uavtrack_layer(search DEPS uavtrack_io uavtrack_pcl_deps nanoflann::nanoflann ${OCTOMAP_LIBRARIES})
target_include_directories(uavtrack_search SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
uavtrack_layer(track DEPS uavtrack_search Boost::headers)
target_include_directories(uavtrack_track SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
uavtrack_layer(eval DEPS uavtrack_track)
uavtrack_layer(engine DEPS uavtrack_eval uavtrack_sim TBB::tbb)
uavtrack_layer(plot DEPS uavtrack_core uavtrack_opencv_deps Freetype::Freetype PNG::PNG)
uavtrack_layer(perf DEPS uavtrack_io uavtrack_plot nlohmann_json::nlohmann_json)
uavtrack_layer(report DEPS uavtrack_engine uavtrack_plot)

# ROS bag importer: its own library so only the importer pays for the rosbag headers.
file(GLOB rosbag_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/rosbag/*.cpp)
if(rosbag_sources)
  add_library(uavtrack_io_rosbag STATIC ${rosbag_sources})
  target_include_directories(uavtrack_io_rosbag PRIVATE ${PROJECT_SOURCE_DIR}/src/io/rosbag
                                                    ${PROJECT_SOURCE_DIR}/src/io)
  target_link_libraries(uavtrack_io_rosbag PUBLIC uavtrack_io PRIVATE uavtrack_rosbag_deps)
endif()

# ROS 2 bag importer and MCAP export: the project's own MCAP / SQLite / CDR readers, with Debian's
# libzstd and liblz4 for MCAP chunks and libsqlite3 for .db3 files.
pkg_check_modules(ROSBAG2_DEPS REQUIRED IMPORTED_TARGET libzstd liblz4 sqlite3)
file(GLOB rosbag2_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/rosbag2/*.cpp)
add_library(uavtrack_io_rosbag2 STATIC ${rosbag2_sources})
target_include_directories(uavtrack_io_rosbag2 PRIVATE ${PROJECT_SOURCE_DIR}/src/io/rosbag2
                                                       ${PROJECT_SOURCE_DIR}/src/io)
target_link_libraries(uavtrack_io_rosbag2 PUBLIC uavtrack_io PRIVATE PkgConfig::ROSBAG2_DEPS)

# ---------------------------------------------------------------------------------------------
# CLI: subcommands register themselves, so they are compiled straight into the executable.
file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(uavtrack ${cli_sources})
target_link_libraries(uavtrack PRIVATE uavtrack_report uavtrack_perf CLI11::CLI11)
if(TARGET uavtrack_io_rosbag)
  target_link_libraries(uavtrack PRIVATE uavtrack_io_rosbag)
endif()
target_link_libraries(uavtrack PRIVATE uavtrack_io_rosbag2)
target_compile_definitions(uavtrack PRIVATE ${UAVTRACK_SOURCE_DIR_DEFINE})

# ---------------------------------------------------------------------------------------------
# Benchmarks: one binary, every bench/*.cpp. No plot, perf or report layer (OpenCV's imgcodecs
# start-up).
if(UAVTRACK_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
endif()
if(UAVTRACK_BENCH AND bench_sources)
  add_executable(uavtrack_bench ${bench_sources})
  target_link_libraries(uavtrack_bench PRIVATE uavtrack_engine benchmark::benchmark_main)
  # Import throughput (bench/io_bench.cpp): MCAP bags through the io layer's own readers, ROS 1
  # bags written with rosbag (the tests' raw-message writer, tests/io/ros1_messages.hpp).
  target_link_libraries(uavtrack_bench PRIVATE uavtrack_io_rosbag2)
  if(TARGET uavtrack_io_rosbag)
    target_link_libraries(uavtrack_bench PRIVATE uavtrack_io_rosbag uavtrack_rosbag_deps)
    target_compile_definitions(uavtrack_bench PRIVATE UAVTRACK_BENCH_ROS1)
  endif()
  # Each benchmark file registers itself at static initialisation under names of its own choosing;
  # five TUs, so batching buys little.
  set_target_properties(uavtrack_bench PROPERTIES UNITY_BUILD OFF)
  # src/search for the floor benchmark, which hashes with the voxel-hash kernel.
  target_include_directories(uavtrack_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench
                                                    ${PROJECT_SOURCE_DIR}/src/search
                                                    ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(uavtrack_bench PRIVATE ${UAVTRACK_SOURCE_DIR_DEFINE})
endif()

# ---------------------------------------------------------------------------------------------
# Tests: tests/<layer>/*.cpp in four executables, not one per layer (docs/perf.md, "Build time":
# a link, gtest's main and a discovery run each, and unity batches that span layers). Each test's
# layer (the folder of its source) is its ctest label: `ctest -L track` runs one layer's tests.
if(UAVTRACK_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  set(UAVTRACK_TEST_TMPDIR ${PROJECT_BINARY_DIR}/test-tmp/)
  file(MAKE_DIRECTORY ${UAVTRACK_TEST_TMPDIR})
  include(GoogleTest)
  # What ctest runs, and nothing else (`make test` builds this target, not the benchmarks).
  add_custom_target(uavtrack_tests)
  add_dependencies(uavtrack_tests uavtrack)
  # The tests' own code (the cases, gtest, the expected values) is built for build time: -O1
  # compiles a test TU in 24-31 % less CPU than -O3 (docs/perf.md, "Build time"). The libraries
  # under test keep the build type's optimisation; IEEE arithmetic is the same at every level
  # (no fast-math, no FMA on baseline x86-64), so no result changes.
  function(uavtrack_test_optimisation target)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  endfunction()
  # gtest's main, plus the listing of each test's layer that ctest's labels come from (written
  # atomically: io, which every test executable links).
  add_library(uavtrack_test_main STATIC ${PROJECT_SOURCE_DIR}/tests/test_main.cpp)
  target_link_libraries(uavtrack_test_main PUBLIC GTest::gtest GTest::gmock PRIVATE uavtrack_io)
  uavtrack_test_optimisation(uavtrack_test_main)

  # The layers a layer's library links, itself included: what its tests may include and link.
  function(uavtrack_layers_below layer out)
    set(layers ${layer})
    get_target_property(deps uavtrack_${layer} INTERFACE_LINK_LIBRARIES)
    foreach(dep ${deps})
      if(dep MATCHES "^uavtrack_(core|io|sim|search|track|eval|engine|plot|perf|report)$")
        uavtrack_layers_below(${CMAKE_MATCH_1} below)
        list(APPEND layers ${below})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES layers)
    set(${out} ${layers} PARENT_SCOPE)
  endfunction()
  # One executable holds several layers' tests, so its link no longer stops a test from using a
  # layer to its right: the includes are checked here instead, at configure time (the cli layer
  # is an executable: its tests may use what it links, report and perf).
  function(uavtrack_check_test_includes layer)
    set(allowed ${layer})
    set(below_of ${layer})
    if(layer STREQUAL "cli")
      set(below_of report perf)
    endif()
    foreach(below ${below_of})
      uavtrack_layers_below(${below} layers)
      list(APPEND allowed ${layers})
    endforeach()
    list(REMOVE_DUPLICATES allowed)
    file(GLOB files ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp ${PROJECT_SOURCE_DIR}/tests/${layer}/*.hpp)
    foreach(file ${files})
      file(STRINGS ${file} includes REGEX "^#include \"(uavtrack/)?[a-z]+/")
      foreach(line ${includes})
        string(REGEX REPLACE "^#include \"(uavtrack/)?([a-z]+)/.*" "\\2" included "${line}")
        if(NOT included IN_LIST allowed)
          list(JOIN allowed ", " names)
          message(FATAL_ERROR "${file}: ${line}: the ${layer} tests may include only ${names}")
        endif()
      endforeach()
    endforeach()
  endfunction()

  # The allocation counter replaces the global operator new and delete (with malloc and free), so
  # the one test that counts allocations has an executable of its own: the other tests keep the
  # runtime's operators (and, under ASan, its new/delete mismatch checks).
  set(allocation_test_sources ${PROJECT_SOURCE_DIR}/tests/engine/test_hot_loop_allocations.cpp
                              ${PROJECT_SOURCE_DIR}/tests/engine/allocation_counter.cpp)
  # Inlined into a caller's TU (a unity batch), GCC takes its malloc/free pairs for mismatched
  # (-Wmismatched-new-delete).
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/engine/allocation_counter.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

  # An executable of the tests of LAYERS (or of SOURCES, in layer LAYERS), linking those layers.
  function(uavtrack_test_executable target)
    cmake_parse_arguments(ARG "" "" "LAYERS;SOURCES" ${ARGN})
    set(sources ${ARG_SOURCES})
    foreach(layer ${ARG_LAYERS})
      uavtrack_check_test_includes(${layer})
      if(NOT ARG_SOURCES)
        file(GLOB layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp)
        list(REMOVE_ITEM layer_sources ${allocation_test_sources})
        list(APPEND sources ${layer_sources})
      endif()
    endforeach()
    add_executable(${target} ${sources})
    # Batches of 16 test files: a test batch spends ~3 s on what every file includes (gtest,
    # Eigen, nlohmann::json), whatever its size.
    set_target_properties(${target} PROPERTIES UNITY_BUILD_BATCH_SIZE 16)
    add_dependencies(uavtrack_tests ${target})
    uavtrack_test_optimisation(${target})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${target} PRIVATE ${UAVTRACK_SOURCE_DIR_DEFINE}
      UAVTRACK_CLI_PATH="$<TARGET_FILE:uavtrack>")
    foreach(layer ${ARG_LAYERS})
      target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/${layer})
      if(layer STREQUAL "cli")
        target_link_libraries(${target} PRIVATE uavtrack_report)
        add_dependencies(${target} uavtrack)
      else()
        target_link_libraries(${target} PRIVATE uavtrack_${layer})
      endif()
      if(layer STREQUAL "io" AND TARGET uavtrack_io_rosbag)
        target_link_libraries(${target} PRIVATE uavtrack_io_rosbag uavtrack_rosbag_deps)
        add_dependencies(${target} uavtrack)
      endif()
      if(layer STREQUAL "io")  # the tests' own MCAP / SQLite writers compress and write with these
        target_link_libraries(${target} PRIVATE uavtrack_io_rosbag2 PkgConfig::ROSBAG2_DEPS)
        target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/io/rosbag2)
      endif()
    endforeach()
    target_link_libraries(${target} PRIVATE uavtrack_test_main)
    # NO_PRETTY_VALUES: a test's name is gtest's (Inst/Suite.Test/param), not one with its
    # printed parameter, which CMake 3.25 appends whole to names not ending in a number: for
    # structs their bytes, padding and pointers included, so the names changed from run to run.
    # TEST_TMPDIR in the build tree: the tests' scratch folders (::testing::TempDir()) are then
    # private to it, so two build trees testing at once (a worktree, the sanitizer tree) never
    # share the system temp folder's uavtrack_* folders.
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                         NO_PRETTY_VALUES
                         PROPERTIES ENVIRONMENT "UAVTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                         ENVIRONMENT_MODIFICATION "TEST_TMPDIR=set:${UAVTRACK_TEST_TMPDIR}")
    set(layers_file ${PROJECT_BINARY_DIR}/${target}_layers.txt)
    add_custom_command(TARGET ${target} POST_BUILD BYPRODUCTS ${layers_file}
                       COMMAND ${target} --uavtrack_list_layers=${layers_file} VERBATIM)
    # The labels, by name (tests/labels.cmake). Unbuilt (no ${target}_TESTS), the executable is
    # ctest's ${target}_NOT_BUILT test instead.
    set(target_labels ${PROJECT_BINARY_DIR}/${target}_labels.cmake)
    file(WRITE ${target_labels} "if(DEFINED ${target}_TESTS)
  include([[${PROJECT_SOURCE_DIR}/tests/labels.cmake]])
  uavtrack_label_tests(${target} [[${layers_file}]] \"\${${target}_TESTS}\")
endif()
")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${target_labels})
  endfunction()

  # Grouped by the shared libraries a test process loads at start (ctest starts one per test):
  # the plot, perf and report layers link OpenCV (~140 libraries, ~0.2 s of CPU per start), io
  # the ROS bag libraries and search PCL. One executable of them all took each of the 500 tests
  # 0.03-0.05 s longer to start (the dynamic loader's symbol lookups), 20 CPU s per ctest.
  uavtrack_test_executable(uavtrack_test_data LAYERS core io sim)
  uavtrack_test_executable(uavtrack_test_tracking LAYERS search track eval engine cli)
  uavtrack_test_executable(uavtrack_test_report LAYERS plot perf report)
  uavtrack_test_executable(uavtrack_test_allocations LAYERS engine SOURCES ${allocation_test_sources})

  # The measurement scripts with logic of their own (tests/scripts/test_*.py, Python's unittest).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  file(GLOB script_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scripts/test_*.py)
  foreach(test ${script_tests})
    get_filename_component(name ${test} NAME_WE)
    string(REGEX REPLACE "^test_" "" script ${name})
    string(REPLACE "_" "-" script ${script})
    add_test(NAME scripts.${script}
             COMMAND Python3::Interpreter ${test} ${PROJECT_SOURCE_DIR}/scripts/${script})
    # A unittest skip prints "OK (skipped=N)": counted as ctest's Skipped, which fails CI.
    set_tests_properties(scripts.${script} PROPERTIES LABELS scripts
                         SKIP_REGULAR_EXPRESSION "skipped=[1-9]")
  endforeach()
endif()

# ---------------------------------------------------------------------------------------------
# Fuzzers (clang): every tests/fuzz/fuzz_*.cpp is a harness of the one libFuzzer binary
# `uavtrack_fuzz` (ASan + UBSan; UAVTRACK_FUZZ_TARGET picks the harness, scripts/fuzz runs each),
# and of the corpus replay binary of the tests. Each harness needs the library holding its parser
# (track for the tracker config, engine for sweep configs, report for sweep folders, sim for the
# simulator's JSON, io_rosbag for bags, perf for its history inputs, eval for recording.json's
# numbers, which it evaluates a run with, else io); `uavtrack_fuzzers`
# builds the fuzzer without the rest of the project.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
function(uavtrack_fuzz_link target name)
  if(name STREQUAL "fuzz_config")
    target_link_libraries(${target} PRIVATE uavtrack_track)
  elseif(name STREQUAL "fuzz_sweep_folder")
    target_link_libraries(${target} PRIVATE uavtrack_report)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
  elseif(name MATCHES "^fuzz_sweep_")
    target_link_libraries(${target} PRIVATE uavtrack_engine)
  elseif(name MATCHES "^fuzz_sim_")
    target_link_libraries(${target} PRIVATE uavtrack_sim)
  elseif(name STREQUAL "fuzz_bag")
    target_link_libraries(${target} PRIVATE uavtrack_io_rosbag)
  elseif(name MATCHES "^fuzz_(mcap|cdr|cdr_tree|msg_tree|sqlite|bag_dir)$")
    target_link_libraries(${target} PRIVATE uavtrack_io_rosbag2)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/io/rosbag2
                                                 ${PROJECT_SOURCE_DIR}/src/io)
  elseif(name STREQUAL "fuzz_recording_numbers")
    target_link_libraries(${target} PRIVATE uavtrack_eval)
  elseif(name MATCHES "^fuzz_perf_")
    target_link_libraries(${target} PRIVATE uavtrack_perf)
  else()
    target_link_libraries(${target} PRIVATE uavtrack_io)
  endif()
endfunction()
# The fuzzers and the corpus replays can share one sanitizer tree (`make test-asan` and `make fuzz`
# both use build-san): its libraries are compiled once, with coverage hooks that the replays and
# the tests leave to the sanitizer runtime's no-op defaults.
if(UAVTRACK_FUZZ AND fuzz_sources)
  add_executable(uavtrack_fuzz ${fuzz_sources} ${PROJECT_SOURCE_DIR}/tests/fuzz/libfuzzer_entry.cpp)
  target_compile_options(uavtrack_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(uavtrack_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    uavtrack_fuzz_link(uavtrack_fuzz ${name})
  endforeach()
  add_custom_target(uavtrack_fuzzers DEPENDS uavtrack_fuzz)
endif()
if(UAVTRACK_TESTS AND fuzz_sources)
  # The kept corpus of every fuzz target, replayed by ctest through the same harness (and so
  # under ASan + UBSan in the sanitizer build). Every harness is in one binary: one link and a few
  # unity batches instead of a binary per harness.
  add_executable(uavtrack_fuzz_replay ${fuzz_sources}
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/replay/replay_main.cpp)
  add_dependencies(uavtrack_tests uavtrack_fuzz_replay)
  uavtrack_test_optimisation(uavtrack_fuzz_replay)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    uavtrack_fuzz_link(uavtrack_fuzz_replay ${name})
    string(REGEX REPLACE "^fuzz_" "" corpus ${name})
    add_test(NAME fuzz_corpus.${corpus}
             COMMAND uavtrack_fuzz_replay ${corpus} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${corpus})
    set_tests_properties(fuzz_corpus.${corpus} PROPERTIES LABELS fuzz)
  endforeach()
endif()
