# fastnav_add_module() and fastnav_add_tests(): every library and every test executable of the
# tree declared the same way (as PX4's px4_add_module does), so a folder's CMakeLists.txt says
# what the module is, never how a library is put together.
include_guard(GLOBAL)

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
  add_dependencies(fastnav_module_tests ${exe})
  set(_properties LABELS module)
  if(T_TIMEOUT)
    list(APPEND _properties TIMEOUT ${T_TIMEOUT})
  endif()
  catch_discover_tests(${exe} TEST_PREFIX "${T_PREFIX}" PROPERTIES ${_properties})
endfunction()
