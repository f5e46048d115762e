# libFuzzer targets, one per reader of user input (README.md here). Added by the top-level
# CMakeLists.txt only with -DEODBENCH_FUZZ=ON, which also builds every library with
# -fsanitize=fuzzer-no-link,address,undefined; scripts/fuzz.sh configures, builds and runs.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with CXX=clang++")
endif()

set(eodbench_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
foreach(reader scenario params csv thresholds paper campaign journal rows)
  set(target ${reader}_fuzzer)
  add_executable(${target} ${reader}_fuzzer.cc)
  target_compile_options(${target} PRIVATE ${eodbench_fuzz_flags})
  target_link_options(${target} PRIVATE ${eodbench_fuzz_flags})
  target_link_libraries(${target} PRIVATE bench)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE EODBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
