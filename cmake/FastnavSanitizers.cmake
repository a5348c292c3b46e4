# Sanitizers are build types (PX4 style): -DCMAKE_BUILD_TYPE=Asan | Ubsan | Tsan.
# -g1 (line tables): reports still name each frame's file and line, and the build takes a
# third less time than with -g.
set(_fastnav_san_common "-O1 -g1 -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_ASAN  "${_fastnav_san_common} -fsanitize=address,undefined -fno-sanitize-recover=all" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_UBSAN "${_fastnav_san_common} -fsanitize=undefined -fno-sanitize-recover=all" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_UBSAN "-fsanitize=undefined" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_TSAN  "${_fastnav_san_common} -fsanitize=thread" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)
