cmake_minimum_required(VERSION 3.25)
project(eodbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EODBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EODBENCH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# Compile time (README.md, "Building"): ccache when installed, and precompiled headers for the
# libraries, the CLI and the tests (-DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without them).
include(cmake/CompilerCache.cmake)
option(EODBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(EODBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

option(EODBENCH_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(EODBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EODBENCH_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every number a test or report depends on must be bit-for-bit repeatable: no -ffast-math,
# no FMA contraction that could differ between translation units.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# A precompiled header that cannot be used is otherwise skipped in silence, costing its time.
add_compile_options(-Winvalid-pch)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict overlaps inside std::string's operator+ (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of a campaign's canonical form
find_package(ZLIB REQUIRED)                       # CRC-32 of campaign journal lines
find_package(tinyxml2 REQUIRED)  # Debian: libtinyxml2-dev; edits the MJCF for backlash

include(GNUInstallDirs)
set(EODBENCH_INSTALL_DATADIR "${CMAKE_INSTALL_FULL_DATADIR}/eodbench")
configure_file(bench/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bench/version.h @ONLY)
# The git describe of the tree, regenerated at every build (cmake/BuildId.cmake): the build a
# result names in its provenance (bench/report/provenance.h).
set(EODBENCH_BUILD_ID_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/bench/build_id.cc)
set(build_id_command ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                     -DOUT=${EODBENCH_BUILD_ID_CC} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/BuildId.cmake)
execute_process(COMMAND ${build_id_command})
add_custom_target(build_id_text ALL COMMAND ${build_id_command} BYPRODUCTS ${EODBENCH_BUILD_ID_CC}
                  COMMENT "" VERBATIM)

add_subdirectory(controllers)
add_subdirectory(bench)

if(EODBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(EODBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- cmake --install: the binary, its data, and the package plugins build against.
set(EODBENCH_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/eodbench")
install(TARGETS eodbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS controllers conformance EXPORT eodbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY controllers/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eodbench/controllers
        FILES_MATCHING PATTERN "*.h")
install(FILES bench/plugin/plugin_api.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eodbench/bench/plugin)
install(FILES bench/catalog/law_entry.h bench/catalog/tuning_box.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eodbench/bench/catalog)
install(DIRECTORY models scenarios campaigns DESTINATION ${EODBENCH_DATA_SUBDIR}
        PATTERN "README.md" EXCLUDE)
install(FILES reports/paper.json reports/thresholds.json DESTINATION ${EODBENCH_DATA_SUBDIR}/reports)
# The output formats (docs/formats.md) and their JSON Schemas, for validating results elsewhere.
install(FILES docs/formats.md DESTINATION ${EODBENCH_DATA_SUBDIR}/docs)
install(DIRECTORY docs/schemas DESTINATION ${EODBENCH_DATA_SUBDIR}/docs)
install(PROGRAMS scripts/campaign_figures.py scripts/figures.py scripts/settling_readings.py
        DESTINATION ${EODBENCH_DATA_SUBDIR}/scripts)
install(FILES scripts/eodbench_laws.py DESTINATION ${EODBENCH_DATA_SUBDIR}/scripts)
# The Slurm scripts, and bin/eodbench-slurm: submit.sh with this install's binary as its default.
install(PROGRAMS scripts/slurm/submit.sh scripts/slurm/sweep.sbatch scripts/slurm/merge.sbatch
        DESTINATION ${EODBENCH_DATA_SUBDIR}/slurm)
file(RELATIVE_PATH EODBENCH_SLURM_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${EODBENCH_DATA_SUBDIR}/slurm)
configure_file(scripts/slurm/eodbench-slurm.in ${CMAKE_CURRENT_BINARY_DIR}/eodbench-slurm @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/eodbench-slurm DESTINATION ${CMAKE_INSTALL_BINDIR})
include(cmake/PythonPackage.cmake)  # python/eodbench, the reader
install(EXPORT eodbenchTargets NAMESPACE eodbench::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eodbench)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/eodbenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/eodbenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eodbench
  PATH_VARS CMAKE_INSTALL_BINDIR EODBENCH_DATA_SUBDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/eodbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/eodbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/eodbenchConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eodbench)
