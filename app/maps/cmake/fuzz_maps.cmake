# The maps' fuzz targets (sources in tests/fuzz/), three ways, as hal/pioneer's packet target:
#  - FASTNAV_FUZZ=ON with clang (scripts/fuzz): ordinary libFuzzer + ASan + UBSan executables.
#  - the default (GCC) build, when clang++ links -fsanitize=fuzzer: the ROS YAML, image and ARIA
#    targets are built by clang through custom commands (the readers' sources, each compiled
#    once, linked into every target) and fuzzed for 10 s each by the default test suite.
#  - otherwise: the harnesses with the standalone driver (corpus + deterministic mutations).
# fuzz_movingai keeps its standalone smoke run in the default suite (corpus + 20,000 mutations).
set(_maps_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(_maps_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
# name -> libFuzzer's -max_len: a map header or YAML needs little; images a few kB.
set(_maps_fuzz_targets ros_yaml aria_map map_image)
set(_maps_fuzz_max_len_ros_yaml 4096)
set(_maps_fuzz_max_len_aria_map 4096)
set(_maps_fuzz_max_len_map_image 16384)
set(_maps_fuzz_seconds 10)

set(_maps_fuzz_mode none)
if(_fastnav_libfuzzer)
  set(_maps_fuzz_mode libfuzzer_native)
elseif(FASTNAV_BUILD_TESTS)
  find_program(FASTNAV_CLANGXX NAMES clang++ clang++-14 DOC "clang++ for the libFuzzer targets of the default build")
  if(FASTNAV_CLANGXX AND NOT DEFINED FASTNAV_CLANGXX_LIBFUZZER)
    set(_probe_dir ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer-probe)
    file(WRITE ${_probe_dir}/probe.cpp
      "#include <cstddef>\n#include <cstdint>\n"
      "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
    execute_process(
      COMMAND ${FASTNAV_CLANGXX} -std=c++20 -fsanitize=fuzzer,address,undefined probe.cpp -o probe
      WORKING_DIRECTORY ${_probe_dir} RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_QUIET)
    if(_probe_rc EQUAL 0)
      set(FASTNAV_CLANGXX_LIBFUZZER ON CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
    else()
      set(FASTNAV_CLANGXX_LIBFUZZER OFF CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
    endif()
  endif()
  if(FASTNAV_CLANGXX AND FASTNAV_CLANGXX_LIBFUZZER)
    set(_maps_fuzz_mode libfuzzer_clang)
  else()
    message(STATUS "maps fuzz targets: clang++ with libFuzzer not found (scripts/deps installs clang and "
                   "libclang-rt-14-dev); building them with the standalone driver")
    set(_maps_fuzz_mode standalone)
  endif()
endif()

# fuzz_movingai: as before.
if(FASTNAV_BUILD_TESTS OR FASTNAV_FUZZ)
  if(_fastnav_libfuzzer)
    add_executable(fuzz_movingai ${_maps_fuzz_dir}/fuzz_movingai.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/movingai.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/file_bytes.cpp)
    target_include_directories(fuzz_movingai PRIVATE
      ${CMAKE_CURRENT_SOURCE_DIR}/include $<TARGET_PROPERTY:fastnav::core,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_options(fuzz_movingai PRIVATE ${_maps_fuzz_flags})
    target_link_options(fuzz_movingai PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_movingai PRIVATE fastnav_warnings)
  else()
    add_executable(fuzz_movingai ${_maps_fuzz_dir}/fuzz_movingai.cpp ${_maps_fuzz_dir}/standalone_driver.cpp)
    target_link_libraries(fuzz_movingai PRIVATE fastnav::maps fastnav_warnings)
  endif()
endif()
if(FASTNAV_BUILD_TESTS)
  if(_fastnav_libfuzzer)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/movingai)
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME "fuzz: movingai smoke"
      COMMAND fuzz_movingai -runs=20000 -seed=1 ${_work} ${_maps_fuzz_dir}/corpus/movingai)
  else()
    add_test(NAME "fuzz: movingai smoke"
      COMMAND fuzz_movingai ${_maps_fuzz_dir}/corpus/movingai 20000 1)
  endif()
  set_tests_properties("fuzz: movingai smoke" PROPERTIES TIMEOUT 120)
endif()

# The readers' libraries, for the targets built outside fastnav_maps.
set(_maps_fuzz_libs ${FASTNAV_NETPBM_LIBRARY} ${PNG_LIBRARIES})

if(_maps_fuzz_mode STREQUAL "libfuzzer_native")
  foreach(_name IN LISTS _maps_fuzz_targets)
    add_executable(fuzz_${_name} ${_maps_fuzz_dir}/fuzz_${_name}.cpp ${FASTNAV_MAPS_READER_SOURCES})
    target_include_directories(fuzz_${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
      $<TARGET_PROPERTY:fastnav::core,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_options(fuzz_${_name} PRIVATE ${_maps_fuzz_flags})
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${_name} PRIVATE yaml-cpp fastnav_netpbm PNG::PNG fastnav_warnings)
  endforeach()
elseif(_maps_fuzz_mode STREQUAL "libfuzzer_clang")
  # Each reader source is compiled once (depfiles track the headers), then linked per target.
  set(_obj_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz-objects)
  file(MAKE_DIRECTORY ${_obj_dir})
  get_target_property(_core_includes fastnav_core INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM _core_includes PREPEND -I)
  set(_cxx_flags -std=c++20 -O1 ${_maps_fuzz_flags} "$<TARGET_PROPERTY:fastnav_warnings,INTERFACE_COMPILE_OPTIONS>"
      -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${CMAKE_CURRENT_SOURCE_DIR}/src ${_core_includes})
  # Netpbm's headers are usually under /usr/include, which -isystem must not reorder.
  if(NOT FASTNAV_NETPBM_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    list(APPEND _cxx_flags -isystem ${FASTNAV_NETPBM_INCLUDE_DIR})
  endif()
  set(_reader_objects "")
  foreach(_src IN LISTS FASTNAV_MAPS_READER_SOURCES)
    get_filename_component(_stem ${_src} NAME_WE)
    set(_obj ${_obj_dir}/${_stem}.o)
    add_custom_command(OUTPUT ${_obj}
      COMMAND ${FASTNAV_CLANGXX} ${_cxx_flags} -MD -MF ${_obj}.d -c ${_src} -o ${_obj}
      DEPENDS ${_src} DEPFILE ${_obj}.d
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "clang++ (libFuzzer, ASan, UBSan) ${_stem}.cpp")
    list(APPEND _reader_objects ${_obj})
  endforeach()
  foreach(_name IN LISTS _maps_fuzz_targets)
    set(_harness ${_maps_fuzz_dir}/fuzz_${_name}.cpp)
    set(_harness_obj ${_obj_dir}/fuzz_${_name}.o)
    set(_out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_${_name})
    add_custom_command(OUTPUT ${_harness_obj}
      COMMAND ${FASTNAV_CLANGXX} ${_cxx_flags} -MD -MF ${_harness_obj}.d -c ${_harness} -o ${_harness_obj}
      DEPENDS ${_harness} DEPFILE ${_harness_obj}.d
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "clang++ (libFuzzer, ASan, UBSan) fuzz_${_name}.cpp")
    add_custom_command(OUTPUT ${_out}
      COMMAND ${FASTNAV_CLANGXX} -fsanitize=fuzzer,address,undefined ${_harness_obj} ${_reader_objects}
              $<TARGET_FILE:yaml-cpp> ${_maps_fuzz_libs} -o ${_out}
      DEPENDS ${_harness_obj} ${_reader_objects}
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "Linking fuzz_${_name} with clang++ and libFuzzer")
    add_custom_target(fuzz_${_name} ALL DEPENDS ${_out})
  endforeach()
elseif(_maps_fuzz_mode STREQUAL "standalone")
  foreach(_name IN LISTS _maps_fuzz_targets)
    add_executable(fuzz_${_name} ${_maps_fuzz_dir}/fuzz_${_name}.cpp ${_maps_fuzz_dir}/standalone_driver.cpp)
    target_include_directories(fuzz_${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(fuzz_${_name} PRIVATE fastnav::maps fastnav_warnings)
  endforeach()
endif()

if(FASTNAV_BUILD_TESTS)
  foreach(_name IN LISTS _maps_fuzz_targets)
    string(REPLACE "_" " " _label ${_name})
    set(_seeds ${_maps_fuzz_dir}/corpus/${_name})
    if(_maps_fuzz_mode MATCHES "^libfuzzer")
      # libFuzzer adds new inputs to its first corpus directory: one in the build tree, so the
      # seeds in the source tree are only read.
      set(_work ${CMAKE_BINARY_DIR}/fuzz-corpus/${_name})
      set(_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/${_name}/)
      file(MAKE_DIRECTORY ${_work} ${_artifacts})
      set(_test "fuzz: ${_label} (libFuzzer, ${_maps_fuzz_seconds} s)")
      add_test(NAME "${_test}"
        COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_${_name} -max_total_time=${_maps_fuzz_seconds}
                -max_len=${_maps_fuzz_max_len_${_name}} -timeout=10 -seed=1 -print_final_stats=1
                -artifact_prefix=${_artifacts} ${_work} ${_seeds})
    else()
      set(_test "fuzz: ${_label} smoke (standalone driver)")
      add_test(NAME "${_test}" COMMAND fuzz_${_name} ${_seeds} 20000 1)
    endif()
    set_tests_properties("${_test}" PROPERTIES TIMEOUT 120)
  endforeach()
endif()
