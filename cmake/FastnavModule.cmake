# fastnav_add_module() and fastnav_add_tests(): every library and every test executable of the
# tree declared the same way (as PX4's px4_add_module does), so a folder's CMakeLists.txt says
# what the module is, never how a library is put together.
include_guard(GLOBAL)

# Precompiled headers, a build-time speed-up only: Catch2's header, parsed by every test source,
# is parsed once per build (not CLI11 or nlohmann-json: CLI11's cost, header-only, is the code it
# compiles into every source that includes it, which a precompiled header does not save, and
# a precompiled nlohmann-json saved 0.8 s in each of its 12 sources and cost 2.5 s to make). A
# source gets a precompiled header only when it includes one of its headers itself (or through
# a header of its own folder), and it keeps its own #includes: with -DFASTNAV_PCH=OFF every
# source builds as before. With GCC one precompiled header serves every target of the same
# build (REUSE_FROM: same flags; the -D definitions that differ between the targets are not
# used by that header, and GCC's -Winvalid-pch, an error under fastnav_warnings' -Werror, says
# so if one ever is); other compilers compare every -D, so there each target precompiles its own.
option(FASTNAV_PCH "Precompile Catch2's header once for every test source" ON)

# Whether <file> includes a header whose name matches <regex>, itself or through a quoted
# #include found beside it or in <dirs> (one level down).
function(_fastnav_includes_any out file regex depth)
  set(${out} OFF PARENT_SCOPE)
  file(STRINGS ${file} _lines REGEX "^[ \t]*#[ \t]*include")
  get_filename_component(_here ${file} DIRECTORY)
  foreach(_line IN LISTS _lines)
    if(_line MATCHES "#[ \t]*include[ \t]*[<\"](${regex})[>\"]")
      set(${out} ON PARENT_SCOPE)
      return()
    endif()
    if(depth GREATER 0 AND _line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(_name ${CMAKE_MATCH_1})
      foreach(_dir IN LISTS _here ARGN)
        if(EXISTS ${_dir}/${_name} AND NOT IS_DIRECTORY ${_dir}/${_name})
          math(EXPR _next "${depth} - 1")
          _fastnav_includes_any(_inner ${_dir}/${_name} "${regex}" ${_next} ${ARGN})
          if(_inner)
            set(${out} ON PARENT_SCOPE)
            return()
          endif()
          break()
        endif()
      endforeach()
    endif()
  endforeach()
endfunction()

# fastnav_precompile(<target>
#   HEADERS <headers...>                  e.g. <catch2/catch.hpp>
#   [REUSE_FROM <pch target>]             GCC: that target's precompiled header (same headers)
#   [MATCH <regex>])                      the sources that use it include a header matching
#                                         <regex> (default: the HEADERS' names); the others
#                                         skip it
function(fastnav_precompile target)
  cmake_parse_arguments(PARSE_ARGV 1 P "" "REUSE_FROM;MATCH" "HEADERS")
  if(NOT FASTNAV_PCH)
    return()
  endif()
  if(NOT P_MATCH)
    set(P_MATCH "")
    foreach(_h IN LISTS P_HEADERS)
      string(REGEX REPLACE "^[<\"](.*)[>\"]$" "\\1" _h "${_h}")
      string(REGEX REPLACE "([.+])" "\\\\\\1" _h "${_h}")
      list(APPEND P_MATCH "${_h}")
    endforeach()
    list(JOIN P_MATCH "|" P_MATCH)
  endif()
  if(P_REUSE_FROM AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_precompile_headers(${target} REUSE_FROM ${P_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${P_HEADERS})
  endif()
  get_target_property(_sources ${target} SOURCES)
  get_target_property(_source_dir ${target} SOURCE_DIR)
  get_target_property(_includes ${target} INCLUDE_DIRECTORIES)
  set(_dirs "")
  foreach(_dir IN LISTS _includes)
    if(NOT _dir MATCHES "\\$<" AND IS_ABSOLUTE "${_dir}")
      list(APPEND _dirs ${_dir})
    endif()
  endforeach()
  set(_skip "")
  foreach(_src IN LISTS _sources)
    if(_src MATCHES "\\$<" OR NOT _src MATCHES "\\.(cpp|cc|cxx)$")
      continue()
    endif()
    cmake_path(ABSOLUTE_PATH _src BASE_DIRECTORY ${_source_dir} OUTPUT_VARIABLE _path)
    _fastnav_includes_any(_uses ${_path} "${P_MATCH}" 1 ${_dirs})
    if(NOT _uses)
      list(APPEND _skip ${_path})
    endif()
  endforeach()
  set(_used 0)
  foreach(_src IN LISTS _sources)
    if(_src MATCHES "\\.(cpp|cc|cxx)$")
      math(EXPR _used "${_used} + 1")
    endif()
  endforeach()
  list(LENGTH _skip _skipped)
  if(NOT P_REUSE_FROM AND _skipped EQUAL _used)
    # CMake makes a precompiled header only for a target with a source that uses it.
    message(FATAL_ERROR "fastnav_precompile(${target}): no source of it includes ${P_HEADERS}")
  endif()
  if(_skip)
    set_source_files_properties(${_skip} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()

# fastnav_add_module(<name>               target fastnav_<name>, alias fastnav::<name>
#   [SOURCES <files...>]                   none: a header-only (INTERFACE) module
#   [DEPENDS <targets...>]                 public: its headers include theirs
#   [PRIVATE_DEPENDS <targets...>]         used by its sources only
#   [PRIVATE_INCLUDES <dirs...>]           e.g. src/ for headers the sources share
#   [INCLUDE_DIR <dir>]                    the public include folder, when it is not the
#                                          folder's include/ (a file included from other
#                                          folders, as app/maps/maps_text.cmake is)
#   [STATIC_RULES])                        the core's rules: -fno-exceptions -fno-rtti (code
#                                          that is flashed: core, codecs, the controller)
# The folder's include/ (when it has one) is the public include folder unless INCLUDE_DIR names
# another (which must exist); the project's warnings apply to the sources. SOURCES and
# PRIVATE_INCLUDES are relative to the calling folder (absolute in a file included from others).
function(fastnav_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 M "STATIC_RULES" "INCLUDE_DIR" "SOURCES;DEPENDS;PRIVATE_DEPENDS;PRIVATE_INCLUDES")
  if(M_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "fastnav_add_module(${name}): unknown arguments: ${M_UNPARSED_ARGUMENTS}")
  endif()
  set(_target fastnav_${name})
  if(M_INCLUDE_DIR)
    cmake_path(ABSOLUTE_PATH M_INCLUDE_DIR BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE _include)
    if(NOT IS_DIRECTORY ${_include})
      message(FATAL_ERROR "fastnav_add_module(${name}): INCLUDE_DIR ${_include} is not a folder")
    endif()
  else()
    set(_include ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  if(NOT M_SOURCES)
    add_library(${_target} INTERFACE)
    if(EXISTS ${_include})
      target_include_directories(${_target} INTERFACE ${_include})
    endif()
    target_link_libraries(${_target} INTERFACE ${M_DEPENDS})
  else()
    add_library(${_target} STATIC ${M_SOURCES})
    if(EXISTS ${_include})
      target_include_directories(${_target} PUBLIC ${_include})
    endif()
    target_include_directories(${_target} PRIVATE ${M_PRIVATE_INCLUDES})
    target_link_libraries(${_target} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS} fastnav_warnings)
    if(M_STATIC_RULES)
      target_compile_options(${_target} PRIVATE -fno-exceptions -fno-rtti)
    endif()
  endif()
  add_library(fastnav::${name} ALIAS ${_target})
endfunction()

# fastnav_add_tests(<executable>           a Catch2 executable; each TEST_CASE becomes a CTest test
#                                          labelled `module`, built by target fastnav_module_tests
#   PREFIX "<text>"                         the tests' names start with it ("navigator: ")
#   SOURCES <files...>
#   [DEPENDS <targets...>]                  what the tests link besides the Catch2 main
#   [INCLUDES <dirs...>]                    private include folders (a module's src/, its tests/)
#   [DEFINITIONS <defs...>]
#   [TIMEOUT <seconds>]                     per test (real devices, long runs)
#   [COUNT_ALLOCATIONS])                    the heap-use counter (tests/core/alloc_counter.cpp):
#                                           replaces operator new/delete and wraps the C
#                                           allocator, so it needs an executable of its own
function(fastnav_add_tests exe)
  if(NOT FASTNAV_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 T "COUNT_ALLOCATIONS" "PREFIX;TIMEOUT" "SOURCES;DEPENDS;INCLUDES;DEFINITIONS")
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "fastnav_add_tests(${exe}): unknown arguments: ${T_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT T_PREFIX OR NOT T_SOURCES)
    message(FATAL_ERROR "fastnav_add_tests(${exe}): PREFIX and SOURCES are required")
  endif()
  add_executable(${exe} ${T_SOURCES})
  target_include_directories(${exe} PRIVATE ${T_INCLUDES})
  target_compile_definitions(${exe} PRIVATE ${T_DEFINITIONS})
  target_link_libraries(${exe} PRIVATE fastnav_test_main ${T_DEPENDS} fastnav_warnings)
  if(T_COUNT_ALLOCATIONS)
    target_sources(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/alloc_counter.cpp)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
    target_link_options(${exe} PRIVATE
      "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=posix_memalign")
  endif()
  fastnav_precompile(${exe} HEADERS <catch2/catch.hpp> REUSE_FROM fastnav_test_pch)
  add_dependencies(fastnav_module_tests ${exe})
  set(_properties LABELS module)
  if(T_TIMEOUT)
    list(APPEND _properties TIMEOUT ${T_TIMEOUT})
  endif()
  catch_discover_tests(${exe} TEST_PREFIX "${T_PREFIX}" PROPERTIES ${_properties})
endfunction()
