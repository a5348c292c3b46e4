# Sanitizers are build types (PX4 style): -DCMAKE_BUILD_TYPE=Asan | Ubsan | Tsan.
# -g1 (line tables): reports still name each frame's file and line, and the build takes a
# third less time than with -g.
set(_fastnav_san_common "-O1 -g1 -fno-omit-frame-pointer")
# UBSan's vptr check needs RTTI, which the code that is flashed is built without
# (fastnav_add_module STATIC_RULES): a test that calls into it would not link.
set(CMAKE_CXX_FLAGS_ASAN  "${_fastnav_san_common} -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_UBSAN "${_fastnav_san_common} -fsanitize=undefined -fno-sanitize=vptr -fno-sanitize-recover=all" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_UBSAN "-fsanitize=undefined" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_TSAN  "${_fastnav_san_common} -fsanitize=thread" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)
