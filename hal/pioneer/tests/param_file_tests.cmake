# Tests of the `.p` file reader (test_param_file.cpp), in an executable of their own; the
# heap-use counter of the core's no-allocation tests checks that the reader allocates nothing.
if(FASTNAV_BUILD_TESTS)
  add_executable(param_file_tests
    ${CMAKE_CURRENT_LIST_DIR}/test_param_file.cpp
    ${PROJECT_SOURCE_DIR}/tests/core/alloc_counter.cpp)
  target_include_directories(param_file_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
  # The fuzz target's seeds are ARIA-looking files: the tests read them as the built-in entries.
  target_compile_definitions(param_file_tests PRIVATE
    FASTNAV_PARAM_FILE_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/param_file")
  target_link_libraries(param_file_tests PRIVATE fastnav_test_main fastnav::pioneer_protocol fastnav_warnings)
  target_link_options(param_file_tests PRIVATE
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=posix_memalign")
  catch_discover_tests(param_file_tests TEST_PREFIX "pioneer: ")
endif()
