include(GoogleTest)

# The tests' precompiled header (GoogleTest, json, Eigen), made once on a target of its own and
# reused by every test binary below.
file(CONFIGURE OUTPUT test_pch.cc CONTENT "// The unit that test_pch's precompiled header is made for.\n")
add_library(test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cc)
target_link_libraries(test_pch PRIVATE GTest::gtest nlohmann_json::nlohmann_json Eigen3::Eigen)
target_precompile_headers(test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core>
  <cmath> <filesystem> <map> <string> <vector>)
# Release compiles the tests at -O2, not -O3: a test unit (GoogleTest's and json's templates)
# compiles in two thirds of the time, and the code under test, in the libraries, is unchanged.
set(eodbench_test_options $<$<CONFIG:Release>:-O2>)
target_compile_options(test_pch PRIVATE ${eodbench_test_options})

# This build's paths (tests/build_paths.h), in one generated unit rather than in every test unit
# as -D macros, so that test units compile alike in any clone and ccache shares them.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/build_paths.cc CONTENT
"// Written by tests/CMakeLists.txt for this build.
#include \"tests/build_paths.h\"

namespace eodbench::build_paths {

const char* SourceDir() { return \"${PROJECT_SOURCE_DIR}\"; }
const char* EodbenchBinary() { return \"$<TARGET_FILE:eodbench>\"; }

}  // namespace eodbench::build_paths
")
add_library(test_build_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/build_paths.cc)
target_include_directories(test_build_paths PRIVATE ${PROJECT_SOURCE_DIR})

# Every test binary's main() (test_main.cc): loads EODBENCH_PLUGIN_PATH's plugins first.
add_library(test_main STATIC test_main.cc)
target_link_libraries(test_main PUBLIC catalog GTest::gtest)
target_compile_options(test_main PRIVATE ${eodbench_test_options})

# One test binary per folder of tests/, named after it (tests/bench/io/ builds bench_io_tests);
# a new *_test.cc in a folder is picked up on the next configure. A unit's own tests go at its
# path: tests/bench/io/csv_test.cc tests bench/io/csv.h (so far bench/io/, bench/campaign/ and
# controllers/conformance/ have such folders). The older suites are flat, one folder per part:
#   tests/controllers/  the laws of controllers/, the conformance suite over every built-in law
#   tests/bench/        the units of bench/ (a file per unit or per topic, e.g. output_set_test.cc)
#   tests/closed_loop/  every law on the MuJoCo plant      tests/cli/     the eodbench binary
#   tests/identify/     bench/identify/                    tests/render/  bench/render/, figures.py
#   tests/plugin/       the example plugin and broken ones (built below)
function(eodbench_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" target "${folder}_tests")
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} test_build_paths test_main)
  target_precompile_headers(${target} REUSE_FROM test_pch)
  target_compile_options(${target} PRIVATE ${eodbench_test_options})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# controllers/ has no MuJoCo in it; its tests must not need it either.
eodbench_test_folder(controllers controllers conformance catalog)
eodbench_test_folder(controllers/conformance controllers conformance)
# bench_tests links conformance for its allocation counter, the one every counting test uses.
eodbench_test_folder(bench bench conformance)
eodbench_test_folder(bench/io bench)
eodbench_test_folder(bench/campaign bench)
eodbench_test_folder(closed_loop bench)
eodbench_test_folder(cli bench)
eodbench_test_folder(identify bench)
if(TARGET bench_render)
  eodbench_test_folder(render bench_render)
endif()

# The example plugin (examples/my_controller), built in-tree from the same sources a user
# builds out of tree, and plugins broken in one way each, for tests/plugin.
set(example_sources ${PROJECT_SOURCE_DIR}/examples/my_controller/src/sliding_mode.cc
                    ${PROJECT_SOURCE_DIR}/examples/my_controller/src/plugin.cc)
add_library(my_controller_plugin MODULE ${example_sources})
target_link_libraries(my_controller_plugin PRIVATE controllers)
target_include_directories(my_controller_plugin PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(my_controller_plugin PROPERTIES OUTPUT_NAME my_controller
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
set(bad_plugin_definitions "")
foreach(fault abi missing_symbol duplicate throws empty bad_start path_name line_break_name
              update_throws update_crashes update_exits update_hangs blank_unit)
  add_library(bad_plugin_${fault} MODULE plugin/bad_plugin.cc)
  target_compile_definitions(bad_plugin_${fault} PRIVATE BAD_PLUGIN_${fault})
  target_link_libraries(bad_plugin_${fault} PRIVATE controllers)
  target_include_directories(bad_plugin_${fault} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(bad_plugin_${fault} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  list(APPEND bad_plugin_definitions BAD_PLUGIN_${fault}="$<TARGET_FILE:bad_plugin_${fault}>")
endforeach()
add_executable(plugin_tests plugin/plugin_cli_test.cc plugin/protocol_cli_test.cc plugin/misbehaving_plugin_test.cc
               plugin/provenance_cli_test.cc plugin/params_cli_test.cc
               ${PROJECT_SOURCE_DIR}/examples/my_controller/src/sliding_mode.cc)
target_link_libraries(plugin_tests PRIVATE bench test_build_paths test_main)
target_precompile_headers(plugin_tests REUSE_FROM test_pch)
target_compile_options(plugin_tests PRIVATE ${eodbench_test_options})
target_include_directories(plugin_tests PRIVATE ${PROJECT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/examples/my_controller/src)
target_compile_definitions(plugin_tests PRIVATE
  EODBENCH_EXAMPLE_PLUGIN="$<TARGET_FILE:my_controller_plugin>" ${bad_plugin_definitions})
# A campaign's parameter file for a plugin's law (campaigns/README.md).
target_sources(plugin_tests PRIVATE plugin/campaign_params_cli_test.cc)
add_dependencies(plugin_tests my_controller_plugin eodbench)
gtest_discover_tests(plugin_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# A fifth law breaks no test: the suites that iterate over the catalog run again with the
# example plugin loaded (EODBENCH_PLUGIN_PATH); test_main.cc fails the run unless the catalog
# then has five closed-loop laws, and fails a filter that selects nothing.
foreach(suite closed_loop_tests bench_tests)
  add_test(NAME FifthLaw.${suite} COMMAND ${suite}
           --gtest_filter=ClosedLoop*:Catalog*:TuningBox*:EveryLaw/*:Tables.*:Abftsmc.*)
  set_tests_properties(FifthLaw.${suite} PROPERTIES
    ENVIRONMENT "EODBENCH_PLUGIN_PATH=$<TARGET_FILE:my_controller_plugin>;EODBENCH_EXPECT_LAWS=5"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(FifthLaw.closed_loop_tests PROPERTIES LABELS slow)

# The in-tree fifth law: what adding a law to this repository touches, made by the build. The
# catalog, bench/catalog/control_laws.cc, is copied with one entry (and its #include) added for
# the example law of examples/my_controller/src/ (standing for its folder under controllers/),
# and the suites that go over the catalog run on the copy: five closed-loop laws, which no other
# file was told about. The copy's object comes before libcatalog.a on the link line, so the
# linker takes its catalog and not the library's.
set(fifth_law_catalog ${PROJECT_SOURCE_DIR}/bench/catalog/control_laws.cc)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fifth_law_catalog})
file(READ ${fifth_law_catalog} catalog_source)
set(replay_entry "      {.law = ReplayLaw(), .needs_schedule = true},")
set(replay_include "#include \"controllers/replay/replay.h\"")
foreach(anchor "${replay_entry}" "${replay_include}")
  string(FIND "${catalog_source}" "${anchor}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tests/CMakeLists.txt (FifthLaw.in_tree): ${fifth_law_catalog} no longer "
                        "has the line '${anchor}' that the fifth law is added beside")
  endif()
endforeach()
string(REPLACE "${replay_entry}"
  "      {.law = MakeControlLaw<my_controller::SlidingModeController>(\"sliding mode, the in-tree fifth law\"), .tuning = {{\"lambda\", 2.0, 200.0, true, 20.0}, {\"k\", 0.5, 12.0, true, 6.0}}, .label = \"SMC\"},\n${replay_entry}"
  catalog_source "${catalog_source}")
string(REPLACE "${replay_include}" "${replay_include}\n#include \"sliding_mode.h\"" catalog_source
  "${catalog_source}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fifth_law/control_laws.cc
     CONTENT "${catalog_source}" @ONLY)
add_executable(fifth_law_tests ${CMAKE_CURRENT_BINARY_DIR}/fifth_law/control_laws.cc
               ${PROJECT_SOURCE_DIR}/examples/my_controller/src/sliding_mode.cc
               closed_loop/closed_loop_test.cc bench/tuning_box_test.cc
               controllers/conformance_test.cc)
target_link_libraries(fifth_law_tests PRIVATE bench conformance test_build_paths test_main)
target_precompile_headers(fifth_law_tests REUSE_FROM test_pch)
target_compile_options(fifth_law_tests PRIVATE ${eodbench_test_options})
target_include_directories(fifth_law_tests PRIVATE ${PROJECT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/examples/my_controller/src)
add_test(NAME FifthLaw.in_tree COMMAND fifth_law_tests)
set_tests_properties(FifthLaw.in_tree PROPERTIES ENVIRONMENT "EODBENCH_EXPECT_LAWS=5"
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS slow)

if(EODBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*_benchmark.cc)
  foreach(source ${benchmark_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE bench benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE EODBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(name STREQUAL "render_benchmark" AND TARGET bench_render)
      target_link_libraries(${name} PRIVATE bench_render)
    endif()
  endforeach()
endif()

# scripts/slurm/submit.sh against a stand-in sbatch: bad input, the pre-flight, what it submits
# (plugins with their SHA-256), the jobs' scripts without an environment, and the install's.
add_test(NAME slurm.submit_script
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/submit_test.sh $<TARGET_FILE:eodbench>
                 $<TARGET_FILE:my_controller_plugin> ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.submit_script PROPERTIES LABELS "slurm;slow" TIMEOUT 120)

# A campaign through a real one-node Slurm cluster started by the test (tests/slurm/): the
# scripts in scripts/slurm/, a killed and requeued task, the merge against a local sweep.
# Skipped (exit 77) without root or without Debian's slurm-wlm and munge; run alone, since it
# times the cluster and keeps both cores busy.
add_test(NAME slurm.array_campaign
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh $<TARGET_FILE:eodbench>
                 $<TARGET_FILE:my_controller_plugin>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.array_campaign PROPERTIES
                     LABELS "slurm;slow" SKIP_RETURN_CODE 77 TIMEOUT 1500 RUN_SERIAL TRUE)

# scripts/identification_figures.py on the committed reports/identification.json.
add_test(NAME scripts.identification_figures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/identification_figures_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.identification_figures PROPERTIES LABELS slow TIMEOUT 120)

# scripts/campaign_figures.py (boxes or points, paired differences) and scripts/sequence_instant.py
# (the instant of the exp3 sequence) on made-up inputs.
foreach(script IN ITEMS campaign_figures sequence_instant)
  add_test(NAME scripts.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script}_test.sh
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.${script} PROPERTIES LABELS slow TIMEOUT 120)
endforeach()

# The layers of bench/ (tests/bench/layers_test.py): each file includes its own layer or lower
# ones only, and only bench/io/subprocess.cc starts processes.
# Every Python test runs the one Python (scripts/python.sh: EODBENCH_PYTHON, else /usr/bin/python3).
set(eodbench_python bash ${PROJECT_SOURCE_DIR}/scripts/python.sh)
add_test(NAME bench.layers
         COMMAND ${eodbench_python} ${CMAKE_CURRENT_SOURCE_DIR}/bench/layers_test.py
                 ${PROJECT_SOURCE_DIR})

# The paired statistics of `eodbench compare` and the campaign summary against scipy and numpy
# (tests/bench/campaign/paired_scipy_test.py), on a fixed runs.csv. Debian's python3-scipy.
add_test(NAME bench.campaign.paired_scipy
         COMMAND ${eodbench_python} ${CMAKE_CURRENT_SOURCE_DIR}/bench/campaign/paired_scipy_test.py
                 $<TARGET_FILE:eodbench>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bench/campaign/data/paired_runs.csv)

# The Python reader (python/eodbench) under pytest (tests/python/README.md), in three parts: on
# the committed reports; on the real outputs of a small run made with this build's eodbench and
# the plugin whose law throws, and the one Python; and where `cmake --install` puts it. Each
# takes 2-15 s (pandas' import alone is half a second): all slow.
set(python_reader_environment
    "EODBENCH=$<TARGET_FILE:eodbench>" "EODBENCH_TEST_PLUGIN=$<TARGET_FILE:bad_plugin_update_throws>"
    "EODBENCH_BUILD_DIR=${PROJECT_BINARY_DIR}" "PYTHONPATH=${PROJECT_SOURCE_DIR}/python"
    "PYTHONDONTWRITEBYTECODE=1")
foreach(part committed outputs install)
  add_test(NAME python.reader.${part}
           COMMAND ${eodbench_python} -m pytest -q -p no:cacheprovider -m ${part}
                   ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.reader.${part} PROPERTIES
                       ENVIRONMENT "${python_reader_environment}" TIMEOUT 300)
endforeach()
set_tests_properties(python.reader.committed python.reader.outputs python.reader.install
                     PROPERTIES LABELS slow)

# The tests labelled slow (tests/slow_tests.cmake, read by ctest after the discovered tests):
# `ctest -LE slow` is the quick loop. The list must name only tests that exist.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/slow_tests.cmake)
add_test(NAME ctest.slow_labels_name_tests
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DLIST=${CMAKE_CURRENT_SOURCE_DIR}/slow_tests.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/slow_labels_test.cmake)
