# ccache as the compiler launcher, when it is installed (Debian: ccache) and no launcher was
# chosen. One cache (ccache's default, ~/.cache/ccache) serves every build on the machine: the
# developer's build/, build-asan/, and CI's clean clone in another folder. For that:
#   - base_dir is the source tree, so the absolute paths CMake passes (sources, -I, the
#     precompiled header) are hashed relative to it and match from any clone;
#   - hash_dir off, so -g builds (RelWithDebInfo, the sanitizer build) match from any clone
#     (their debug info then names the compile folder relative to the clone);
#   - the sloppiness GCC's and clang's precompiled headers need (ccache's manual, "Precompiled
#     headers"): the .gch is made in the same build, just before its users.
# -DEODBENCH_CCACHE=OFF turns it off; `ccache -s` shows the hit rate.
option(EODBENCH_CCACHE "Use ccache as the compiler launcher when it is found" ON)
if(EODBENCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(EODBENCH_CCACHE_PROGRAM ccache)
  find_program(EODBENCH_ENV_PROGRAM env)
  if(EODBENCH_CCACHE_PROGRAM AND EODBENCH_ENV_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${EODBENCH_ENV_PROGRAM}
        CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
        CCACHE_NOHASHDIR=1
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${EODBENCH_CCACHE_PROGRAM})
    message(STATUS "eodbench: compiling through ${EODBENCH_CCACHE_PROGRAM}")
  endif()
endif()
