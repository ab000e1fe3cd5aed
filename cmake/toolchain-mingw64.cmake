# Cross-compiles for 64-bit Windows with Debian's MinGW-w64 (package mingw-w64), POSIX threads
# flavour (std::thread needs it). Used by the `windows` preset (CMakePresets.json) and by
# scripts/windows-deps.sh for GLFW, libpng and freeglut.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(LAB_MINGW x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${LAB_MINGW}-gcc-posix)
set(CMAKE_CXX_COMPILER ${LAB_MINGW}-g++-posix)
set(CMAKE_RC_COMPILER ${LAB_MINGW}-windres)
# The MinGW sysroot (zlib from libz-mingw-w64-dev), then the deps prefix windows-deps.sh fills.
set(CMAKE_FIND_ROOT_PATH /usr/${LAB_MINGW} ${LAB_WINDOWS_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Every .exe carries its C and C++ runtimes and winpthread: nothing but Windows' own DLLs.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -static-libgcc -static-libstdc++")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-static-libgcc")
