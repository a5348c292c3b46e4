# The fuzz target of the ISO-TP decoder (tests/fuzz/fuzz_isotp.cpp), built as
# hal/pioneer/cmake/fuzz_pioneer_packet.cmake builds the packet reader's: libFuzzer with clang
# when FASTNAV_FUZZ=ON (scripts/fuzz), clang++ through a custom command in the default GCC
# build (a 20 s libFuzzer run in the suite), else the standalone driver's deterministic smoke.
set(_it_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(_it_fuzz_harness ${_it_fuzz_dir}/fuzz_isotp.cpp)
set(_it_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
set(_it_fuzz_mode none)
set(_it_includes -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/hal/include)

if(FASTNAV_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_isotp ${_it_fuzz_harness} ${FASTNAV_BRIDGE_CODEC_SOURCES})
  target_include_directories(fuzz_isotp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/hal/include)
  target_compile_options(fuzz_isotp PRIVATE ${_it_fuzz_flags})
  target_link_options(fuzz_isotp PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_isotp PRIVATE fastnav_warnings)
  set(_it_fuzz_mode libfuzzer)
elseif(FASTNAV_BUILD_TESTS)
  # FASTNAV_CLANGXX and FASTNAV_CLANGXX_LIBFUZZER come from the Pioneer target's probe.
  if(FASTNAV_CLANGXX AND FASTNAV_CLANGXX_LIBFUZZER)
    set(_out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_isotp)
    file(GLOB _it_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/fastnav/bridge/*.hpp
         ${PROJECT_SOURCE_DIR}/hal/include/fastnav/hal/*.hpp)
    add_custom_command(OUTPUT ${_out}
      COMMAND ${FASTNAV_CLANGXX} -std=c++20 -O1 ${_it_fuzz_flags}
              "$<TARGET_PROPERTY:fastnav_warnings,INTERFACE_COMPILE_OPTIONS>"
              ${_it_includes} ${_it_fuzz_harness} ${FASTNAV_BRIDGE_CODEC_SOURCES} -o ${_out}
      DEPENDS ${_it_fuzz_harness} ${FASTNAV_BRIDGE_CODEC_SOURCES} ${_it_headers}
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "Building fuzz_isotp with clang++ and libFuzzer")
    add_custom_target(fuzz_isotp ALL DEPENDS ${_out})
    set(_it_fuzz_mode libfuzzer)
  else()
    add_executable(fuzz_isotp ${_it_fuzz_harness} ${_it_fuzz_dir}/standalone_driver.cpp)
    target_link_libraries(fuzz_isotp PRIVATE fastnav::bridge_codec fastnav_warnings)
    set(_it_fuzz_mode standalone)
  endif()
endif()

if(FASTNAV_BUILD_TESTS AND _it_fuzz_mode STREQUAL "libfuzzer")
  set(_work ${CMAKE_BINARY_DIR}/fuzz-corpus/isotp)
  set(_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/isotp/)
  file(MAKE_DIRECTORY ${_artifacts})
  add_test(NAME "fuzz: isotp corpus copy"
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${_it_fuzz_dir}/corpus/isotp ${_work})
  set_tests_properties("fuzz: isotp corpus copy" PROPERTIES FIXTURES_SETUP isotp_fuzz_corpus)
  add_test(NAME "fuzz: isotp segmentation decoder (libFuzzer, 15 s)"
    COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fuzz_isotp -max_total_time=15 -max_len=2048 -seed=1
            -print_final_stats=1 -artifact_prefix=${_artifacts} ${_work})
  set_tests_properties("fuzz: isotp segmentation decoder (libFuzzer, 15 s)" PROPERTIES
    FIXTURES_REQUIRED isotp_fuzz_corpus TIMEOUT 120)
elseif(FASTNAV_BUILD_TESTS AND _it_fuzz_mode STREQUAL "standalone")
  add_test(NAME "fuzz: isotp segmentation decoder smoke (standalone driver)"
    COMMAND fuzz_isotp ${_it_fuzz_dir}/corpus/isotp 20000 1)
  set_tests_properties("fuzz: isotp segmentation decoder smoke (standalone driver)" PROPERTIES TIMEOUT 120)
endif()
