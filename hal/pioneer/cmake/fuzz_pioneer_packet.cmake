# The fuzz target of the packet codec (tests/fuzz/fuzz_pioneer_packet.cpp), three ways:
#  - FASTNAV_FUZZ=ON with clang (scripts/fuzz): an ordinary libFuzzer + ASan + UBSan target.
#  - the default (GCC) build, when clang++ can link -fsanitize=fuzzer: the same executable,
#    built by clang through a custom command (it is only the harness and the codec's sources),
#    and run for 20 s by the default test suite, as the issue asks.
#  - otherwise: the harness with the standalone driver, as the Moving AI target does.
set(_pn_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(_pn_fuzz_harness ${_pn_fuzz_dir}/fuzz_pioneer_packet.cpp)
set(_pn_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
set(_pn_fuzz_mode none)

if(FASTNAV_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_pioneer_packet ${_pn_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES})
  target_include_directories(fuzz_pioneer_packet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fuzz_pioneer_packet PRIVATE fastnav::core fastnav::hal)
  target_compile_options(fuzz_pioneer_packet PRIVATE ${_pn_fuzz_flags})
  target_link_options(fuzz_pioneer_packet PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_pioneer_packet PRIVATE fastnav_warnings)
  set(_pn_fuzz_mode libfuzzer)
elseif(FASTNAV_BUILD_TESTS)
  find_program(FASTNAV_CLANGXX NAMES clang++ clang++-14 DOC "clang++ for the libFuzzer targets of the default build")
  if(FASTNAV_CLANGXX AND NOT DEFINED FASTNAV_CLANGXX_LIBFUZZER)
    # check_cxx_source_compiles would test the main compiler: try clang++ itself.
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
    get_target_property(_pn_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
    set(_out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_pioneer_packet)
    file(GLOB _pn_headers CONFIGURE_DEPENDS
      ${CMAKE_CURRENT_SOURCE_DIR}/include/fastnav/pioneer/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
    add_custom_command(OUTPUT ${_out}
      COMMAND ${FASTNAV_CLANGXX} -std=c++20 -O1 ${_pn_fuzz_flags}
              "$<TARGET_PROPERTY:fastnav_warnings,INTERFACE_COMPILE_OPTIONS>"
              -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/core/include -I${PROJECT_SOURCE_DIR}/hal/include
              -isystem ${_pn_eigen_include}
              ${_pn_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES} -o ${_out}
      DEPENDS ${_pn_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES} ${_pn_headers}
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "Building fuzz_pioneer_packet with clang++ and libFuzzer")
    add_custom_target(fuzz_pioneer_packet ALL DEPENDS ${_out})
    set(_pn_fuzz_mode libfuzzer)
  else()
    message(STATUS "fuzz_pioneer_packet: clang++ with libFuzzer not found (scripts/deps installs clang and "
                   "libclang-rt-14-dev); building it with the standalone driver instead of a 20 s libFuzzer run")
    add_executable(fuzz_pioneer_packet ${_pn_fuzz_harness} ${_pn_fuzz_dir}/standalone_driver.cpp)
    target_link_libraries(fuzz_pioneer_packet PRIVATE fastnav::pioneer_protocol fastnav_warnings)
    set(_pn_fuzz_mode standalone)
  endif()
endif()

if(FASTNAV_BUILD_TESTS AND _pn_fuzz_mode STREQUAL "libfuzzer")
  # libFuzzer adds new inputs to its first corpus directory: a copy in the build tree, made
  # fresh by a fixture so that the source corpus is never written to.
  set(_work ${CMAKE_BINARY_DIR}/fuzz-corpus/pioneer_packet)
  set(_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/pioneer_packet/)
  file(MAKE_DIRECTORY ${_artifacts})
  add_test(NAME "fuzz: pioneer packet corpus copy"
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${_pn_fuzz_dir}/corpus/pioneer_packet ${_work})
  set_tests_properties("fuzz: pioneer packet corpus copy" PROPERTIES FIXTURES_SETUP pioneer_fuzz_corpus)
  add_test(NAME "fuzz: pioneer packet (libFuzzer, 20 s)"
    COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_pioneer_packet -max_total_time=20 -max_len=4096 -seed=1
            -print_final_stats=1 -artifact_prefix=${_artifacts} ${_work})
  set_tests_properties("fuzz: pioneer packet (libFuzzer, 20 s)" PROPERTIES
    FIXTURES_REQUIRED pioneer_fuzz_corpus TIMEOUT 120)
elseif(FASTNAV_BUILD_TESTS AND _pn_fuzz_mode STREQUAL "standalone")
  add_test(NAME "fuzz: pioneer packet smoke (standalone driver)"
    COMMAND fuzz_pioneer_packet ${_pn_fuzz_dir}/corpus/pioneer_packet 20000 1)
  set_tests_properties("fuzz: pioneer packet smoke (standalone driver)" PROPERTIES TIMEOUT 120)
endif()
