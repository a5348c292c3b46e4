# Map and scenario loaders (Moving AI grid benchmarks).
option(FASTNAV_FUZZ "Build the fuzz targets with libFuzzer, ASan and UBSan (clang only)" OFF)

set(_fastnav_libfuzzer OFF)
if(FASTNAV_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(_fastnav_libfuzzer ON)
  else()
    message(WARNING "FASTNAV_FUZZ needs clang; building the fuzz targets with the standalone driver")
  endif()
endif()

add_library(fastnav_maps STATIC
  src/movingai.cpp)
add_library(fastnav::maps ALIAS fastnav_maps)
target_include_directories(fastnav_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_maps PUBLIC fastnav::core PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(maps_tests
    tests/test_movingai_parse.cpp
    tests/test_movingai_shared.cpp)
  target_link_libraries(maps_tests PRIVATE fastnav_test_main fastnav::maps fastnav::core fastnav_warnings)
  target_compile_definitions(maps_tests PRIVATE FASTNAV_SHARED_DIR="${FASTNAV_SHARED_DIR}")
  catch_discover_tests(maps_tests TEST_PREFIX "maps: ")
endif()

# Fuzz targets: sources in tests/fuzz/. Without libFuzzer a standalone driver runs the corpus
# and deterministic mutations, so every normal build keeps the harness compiling and smoke-tested.
set(_fastnav_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
if(FASTNAV_BUILD_TESTS OR FASTNAV_FUZZ)
  if(_fastnav_libfuzzer)
    # The loader's source is compiled into the target so that it, not only the harness, gets
    # coverage and sanitizers; core is used for its headers only (no need to build its library).
    add_executable(fuzz_movingai ${_fastnav_fuzz_dir}/fuzz_movingai.cpp src/movingai.cpp)
    target_include_directories(fuzz_movingai PRIVATE
      ${CMAKE_CURRENT_SOURCE_DIR}/include $<TARGET_PROPERTY:fastnav::core,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_options(fuzz_movingai PRIVATE
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
    target_link_options(fuzz_movingai PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_movingai PRIVATE fastnav_warnings)
  else()
    add_executable(fuzz_movingai ${_fastnav_fuzz_dir}/fuzz_movingai.cpp ${_fastnav_fuzz_dir}/standalone_driver.cpp)
    target_link_libraries(fuzz_movingai PRIVATE fastnav::maps fastnav_warnings)
  endif()
endif()

if(FASTNAV_BUILD_TESTS)
  if(_fastnav_libfuzzer)
    # libFuzzer writes new inputs into its first corpus directory: keep that one in the build tree.
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/movingai)
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME "fuzz: movingai smoke"
      COMMAND fuzz_movingai -runs=20000 -seed=1 ${_work} ${_fastnav_fuzz_dir}/corpus/movingai)
  else()
    add_test(NAME "fuzz: movingai smoke"
      COMMAND fuzz_movingai ${_fastnav_fuzz_dir}/corpus/movingai 20000 1)
  endif()
  set_tests_properties("fuzz: movingai smoke" PROPERTIES TIMEOUT 120)
endif()
