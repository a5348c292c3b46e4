# fastnav_add_fuzzer(): every parser's fuzz target, declared once, built one of three ways:
#  - FASTNAV_FUZZ=ON with clang (scripts/fuzz): an ordinary libFuzzer + ASan + UBSan executable;
#  - the default (GCC) build, when clang++ links -fsanitize=fuzzer: the same binary, built by
#    clang++ through custom commands (each source compiled once per folder, depfiles track the
#    headers), and fuzzed for SECONDS by the default test suite;
#  - otherwise (no clang, or a sanitizer build, which replays the corpora under its own
#    sanitizers): the harness with tests/fuzz/standalone_driver.cpp (corpus + 20,000
#    deterministic mutations).
# libFuzzer writes new inputs into its first corpus folder: that is one in the build tree, so
# the seeds in the source tree are only read. Crashes land in <build>/fuzz-artifacts/<name>/.
#
#   fastnav_add_fuzzer(<target>
#     HARNESS <file>                 LLVMFuzzerTestOneInput (tests/fuzz/)
#     SOURCES <files...>             the code under test, compiled into the libFuzzer binary
#     INCLUDES <dirs...>             its include folders (-I)
#     SYSTEM_INCLUDES_FROM <targets> targets whose include folders come as -isystem (Eigen)
#     LIBRARIES <targets or files>   what the code under test links (yaml-cpp, libpng, ...)
#     STANDALONE_LINK <targets>      what the standalone-driver build links instead
#     CORPUS <dir>                   the seeds
#     LABEL <text>                   the test's name: "fuzz: <text> ..."
#     SECONDS <s> MAX_LEN <bytes>    the default suite's libFuzzer run
#     [SMOKE])                       the suite runs 20,000 inputs instead of SECONDS (libFuzzer
#                                    builds) and never builds it with clang++ in a GCC build
include_guard(GLOBAL)

if(FASTNAV_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FASTNAV_FUZZ needs clang; building the fuzz targets with the standalone driver")
endif()

# Whether clang++ can link a libFuzzer binary here: tried once per build tree (a sanitizer
# build sets FASTNAV_CLANGXX_LIBFUZZER OFF before, so it never builds them).
function(_fastnav_probe_libfuzzer)
  if(DEFINED FASTNAV_CLANGXX_LIBFUZZER)
    return()
  endif()
  find_program(FASTNAV_CLANGXX NAMES clang++ clang++-14 DOC "clang++ for the libFuzzer targets of the default build")
  set(_ok OFF)
  if(FASTNAV_CLANGXX)
    set(_dir ${CMAKE_BINARY_DIR}/libfuzzer-probe)
    file(WRITE ${_dir}/probe.cpp
      "#include <cstddef>\n#include <cstdint>\n"
      "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
    execute_process(COMMAND ${FASTNAV_CLANGXX} -std=c++20 -fsanitize=fuzzer,address,undefined probe.cpp -o probe
      WORKING_DIRECTORY ${_dir} RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_ok ON)
    endif()
  endif()
  if(NOT _ok)
    message(STATUS "fuzz targets: clang++ with libFuzzer not found (scripts/deps installs clang and "
                   "libclang-rt-14-dev); building them with the standalone driver")
  endif()
  set(FASTNAV_CLANGXX_LIBFUZZER ${_ok} CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
endfunction()

# The object of `src` built by clang++ with `flags` in this folder, made once however many
# targets link it; its path in `out`.
function(_fastnav_fuzz_object src out)
  get_filename_component(_stem ${src} NAME_WE)
  string(MD5 _hash ${src})
  string(SUBSTRING ${_hash} 0 8 _hash)
  set(_obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz-objects/${_stem}-${_hash}.o)
  get_property(_made DIRECTORY PROPERTY FASTNAV_FUZZ_OBJECTS)
  if(NOT _obj IN_LIST _made)
    add_custom_command(OUTPUT ${_obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz-objects
      COMMAND ${FASTNAV_CLANGXX} ${ARGN} -MD -MF ${_obj}.d -c ${src} -o ${_obj}
      DEPENDS ${src} DEPFILE ${_obj}.d
      COMMAND_EXPAND_LISTS VERBATIM
      COMMENT "clang++ (libFuzzer, ASan, UBSan) ${_stem}.cpp")
    set_property(DIRECTORY APPEND PROPERTY FASTNAV_FUZZ_OBJECTS ${_obj})
  endif()
  set(${out} ${_obj} PARENT_SCOPE)
endfunction()

function(fastnav_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 F "SMOKE" "HARNESS;CORPUS;LABEL;SECONDS;MAX_LEN"
    "SOURCES;INCLUDES;SYSTEM_INCLUDES_FROM;LIBRARIES;STANDALONE_LINK")
  foreach(_required HARNESS CORPUS LABEL)
    if(NOT F_${_required})
      message(FATAL_ERROR "fastnav_add_fuzzer(${name}): ${_required} is required")
    endif()
  endforeach()
  if(NOT F_SMOKE AND (NOT F_SECONDS OR NOT F_MAX_LEN))
    message(FATAL_ERROR "fastnav_add_fuzzer(${name}): SECONDS and MAX_LEN are required without SMOKE")
  endif()
  string(REGEX REPLACE "^fuzz_" "" _short ${name})
  # (Set here, not beside include_guard: a variable set at include time is seen by that folder only.)
  set(FASTNAV_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  set(_fastnav_fuzz_driver ${PROJECT_SOURCE_DIR}/tests/fuzz/standalone_driver.cpp)

  set(_mode none)
  if(FASTNAV_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(${name} ${F_HARNESS} ${F_SOURCES})
    target_include_directories(${name} PRIVATE ${F_INCLUDES})
    target_link_libraries(${name} PRIVATE ${F_SYSTEM_INCLUDES_FROM} ${F_LIBRARIES} fastnav_warnings)
    target_compile_options(${name} PRIVATE ${FASTNAV_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set(_mode libfuzzer)
  elseif(FASTNAV_BUILD_TESTS)
    if(NOT F_SMOKE)
      _fastnav_probe_libfuzzer()
    endif()
    if(NOT F_SMOKE AND FASTNAV_CLANGXX_LIBFUZZER)
      set(_flags -std=c++20 -O1 ${FASTNAV_FUZZ_FLAGS} "$<TARGET_PROPERTY:fastnav_warnings,INTERFACE_COMPILE_OPTIONS>")
      foreach(_dir IN LISTS F_INCLUDES)
        list(APPEND _flags -I${_dir})
      endforeach()
      foreach(_target IN LISTS F_SYSTEM_INCLUDES_FROM)
        get_target_property(_dirs ${_target} INTERFACE_INCLUDE_DIRECTORIES)
        foreach(_dir IN LISTS _dirs)
          # -isystem on a compiler's own folder (/usr/include) would reorder its search.
          if(NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
            list(APPEND _flags -isystem ${_dir})
          endif()
        endforeach()
      endforeach()
      set(_objects "")
      foreach(_src IN LISTS F_HARNESS F_SOURCES)
        _fastnav_fuzz_object(${_src} _obj ${_flags})
        list(APPEND _objects ${_obj})
      endforeach()
      set(_libs "")
      foreach(_lib IN LISTS F_LIBRARIES)
        if(TARGET ${_lib})
          list(APPEND _libs $<TARGET_FILE:${_lib}>)
        else()
          list(APPEND _libs ${_lib})
        endif()
      endforeach()
      set(_out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
      add_custom_command(OUTPUT ${_out}
        COMMAND ${FASTNAV_CLANGXX} -fsanitize=fuzzer,address,undefined ${_objects} ${_libs} -o ${_out}
        DEPENDS ${_objects}
        COMMAND_EXPAND_LISTS VERBATIM
        COMMENT "Linking ${name} with clang++ and libFuzzer")
      add_custom_target(${name} ALL DEPENDS ${_out})
      set(_mode libfuzzer)
    else()
      add_executable(${name} ${F_HARNESS} ${_fastnav_fuzz_driver})
      target_include_directories(${name} PRIVATE ${F_INCLUDES})
      target_link_libraries(${name} PRIVATE ${F_STANDALONE_LINK} fastnav_warnings)
      set(_mode standalone)
    endif()
  endif()

  if(NOT FASTNAV_BUILD_TESTS)
    return()
  endif()
  if(_mode STREQUAL "libfuzzer")
    set(_work ${CMAKE_BINARY_DIR}/fuzz-corpus/${_short})
    set(_artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/${_short}/)
    file(MAKE_DIRECTORY ${_work} ${_artifacts})
    if(F_SMOKE)
      set(_test "fuzz: ${F_LABEL} smoke")
      set(_run -runs=20000)
    else()
      set(_test "fuzz: ${F_LABEL} (libFuzzer, ${F_SECONDS} s)")
      set(_run -max_total_time=${F_SECONDS} -max_len=${F_MAX_LEN} -timeout=10)
    endif()
    add_test(NAME "${_test}"
      COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name} ${_run} -seed=1 -print_final_stats=1
              -artifact_prefix=${_artifacts} ${_work} ${F_CORPUS})
  else()
    set(_test "fuzz: ${F_LABEL} smoke (standalone driver)")
    add_test(NAME "${_test}" COMMAND ${name} ${F_CORPUS} 20000 1)
  endif()
  set_tests_properties("${_test}" PROPERTIES TIMEOUT 120 LABELS module)
  add_dependencies(fastnav_module_tests ${name})
endfunction()
