# The fuzz target of the `.p` file reader (tests/fuzz/fuzz_param_file.cpp), three ways, as the
# packet target next to it:
#  - FASTNAV_FUZZ=ON with clang (scripts/fuzz): an ordinary libFuzzer + ASan + UBSan target.
#  - the default (GCC) build, when clang++ links -fsanitize=fuzzer (the probe is
#    fuzz_pioneer_packet.cmake's, included first): built by clang through a custom command and
#    run for 10 s by the default test suite.
#  - otherwise: the harness with the standalone driver (corpus + deterministic mutations).
set(_pf_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(_pf_fuzz_harness ${_pf_fuzz_dir}/fuzz_param_file.cpp)
set(_pf_fuzz_seeds ${_pf_fuzz_dir}/corpus/param_file)
set(_pf_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
set(_pf_fuzz_seconds 10)
set(_pf_fuzz_mode none)

if(FASTNAV_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_param_file ${_pf_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES})
  target_include_directories(fuzz_param_file PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(fuzz_param_file PRIVATE ${_pf_fuzz_flags})
  target_link_options(fuzz_param_file PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_param_file PRIVATE fastnav::core fastnav::hal fastnav_warnings)
  set(_pf_fuzz_mode libfuzzer)
elseif(FASTNAV_BUILD_TESTS AND FASTNAV_CLANGXX AND FASTNAV_CLANGXX_LIBFUZZER)
  # The protocol sources include the core's and the HAL interfaces' headers, and Eigen's.
  get_target_property(_pf_core_includes fastnav_core INTERFACE_INCLUDE_DIRECTORIES)
  get_target_property(_pf_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM _pf_core_includes PREPEND -I)
  list(TRANSFORM _pf_eigen_includes PREPEND -isystem)
  set(_out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_param_file)
  file(GLOB _pf_headers CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/include/fastnav/pioneer/*.hpp ${PROJECT_SOURCE_DIR}/core/include/fastnav/core/*.hpp)
  add_custom_command(OUTPUT ${_out}
    COMMAND ${FASTNAV_CLANGXX} -std=c++20 -O1 ${_pf_fuzz_flags}
            "$<TARGET_PROPERTY:fastnav_warnings,INTERFACE_COMPILE_OPTIONS>"
            -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/hal/include ${_pf_core_includes} ${_pf_eigen_includes}
            ${_pf_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES} -o ${_out}
    DEPENDS ${_pf_fuzz_harness} ${FASTNAV_PIONEER_PROTOCOL_SOURCES} ${_pf_headers}
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Building fuzz_param_file with clang++ and libFuzzer")
  add_custom_target(fuzz_param_file ALL DEPENDS ${_out})
  set(_pf_fuzz_mode libfuzzer)
elseif(FASTNAV_BUILD_TESTS)
  add_executable(fuzz_param_file ${_pf_fuzz_harness} ${_pf_fuzz_dir}/standalone_driver.cpp)
  target_link_libraries(fuzz_param_file PRIVATE fastnav::pioneer_protocol fastnav_warnings)
  set(_pf_fuzz_mode standalone)
endif()

if(FASTNAV_BUILD_TESTS AND _pf_fuzz_mode STREQUAL "libfuzzer")
  # libFuzzer adds new inputs to its first corpus directory: one in the build tree, so the
  # seeds in the source tree are only read.
  set(_work ${CMAKE_BINARY_DIR}/fuzz-corpus/param_file)
  set(_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/param_file/)
  file(MAKE_DIRECTORY ${_work} ${_artifacts})
  add_test(NAME "fuzz: param file (libFuzzer, ${_pf_fuzz_seconds} s)"
    COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_param_file -max_total_time=${_pf_fuzz_seconds}
            -max_len=4096 -timeout=10 -seed=1 -print_final_stats=1 -artifact_prefix=${_artifacts}
            ${_work} ${_pf_fuzz_seeds})
  set_tests_properties("fuzz: param file (libFuzzer, ${_pf_fuzz_seconds} s)" PROPERTIES TIMEOUT 120)
elseif(FASTNAV_BUILD_TESTS AND _pf_fuzz_mode STREQUAL "standalone")
  add_test(NAME "fuzz: param file smoke (standalone driver)" COMMAND fuzz_param_file ${_pf_fuzz_seeds} 20000 1)
  set_tests_properties("fuzz: param file smoke (standalone driver)" PROPERTIES TIMEOUT 120)
endif()
