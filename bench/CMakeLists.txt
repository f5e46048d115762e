# The catalog of control laws (catalog/) with the number formatting its messages use: no
# MuJoCo, so that controllers/'s tests can go over every law without it; with the guard of a
# law's run (run_guard.h), which the plugins' adapter reports into.
add_library(catalog
  catalog/control_laws.cc
  catalog/plugins.cc
  catalog/tuning_box.cc
  catalog/run_guard.cc
  io/names.cc
  io/utf8.cc
  io/format.cc
  io/sha256.cc
)
target_include_directories(catalog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(catalog PUBLIC controllers ${CMAKE_DL_LIBS} PRIVATE OpenSSL::Crypto)  # a plugin's SHA-256
set_target_properties(catalog PROPERTIES POSITION_INDEPENDENT_CODE ON)  # as controllers, whose PCH it reuses
target_precompile_headers(catalog REUSE_FROM controllers)

# The test bench: owns MuJoCo, the scenario runner, metrics and all I/O.
add_library(bench
  campaign/campaign.cc
  campaign/journal.cc
  campaign/results_folder.cc
  campaign/run_row.cc
  campaign/sampler.cc
  campaign/paired.cc
  campaign/paired_comparison.cc
  campaign/paired_runs.cc
  campaign/statistics.cc
  campaign/summary.cc
  campaign/sweep.cc
  identify/baselines.cc
  identify/default_arm.cc
  identify/fit_bounds.cc
  identify/identify.cc
  identify/identify_report.cc
  identify/prediction.cc
  identify/settling_readings.cc
  io/counter_random.cc
  io/csv.cc
  io/data_files.cc
  io/demand.cc
  io/files.cc
  io/json_reader.cc
  io/output_set.cc
  io/streamed_file.cc
  io/subprocess.cc
  io/temporaries.cc
  metrics/metric_table.cc
  metrics/metrics.cc
  metrics/metrics_json.cc
  metrics/tool_kinematics.cc
  metrics/tool_metrics.cc
  metrics/trace_metrics.cc
  plant/effect_table.cc
  plant/mujoco_model.cc
  plant/plant_model.cc
  plant/worm_gear.cc
  report/claims.cc
  report/paper.cc
  report/tables.cc
  report/tables_markdown.cc
  report/thresholds.cc
  plant/plant.cc
  runner/controller_setup.cc
  runner/experiment.cc
  runner/batch.cc
  runner/isolation.cc
  runner/job_pool.cc
  runner/memory_budget.cc
  runner/model_cache.cc
  runner/prepared_scenario.cc
  runner/provenance.cc
  runner/run_plan.cc
  runner/run_report.cc
  runner/simulation.cc
  scenario/reference.cc
  scenario/scenario.cc
  scenario/set_at_pointer.cc
  sensitivity/effects.cc
  sensitivity/report.cc
  sensitivity/study.cc
  sensors/sensor_model.cc
  tuning/nelder_mead.cc
  tuning/box_overrides.cc
  tuning/tuner.cc
  tuning/protocol.cc
  ${EODBENCH_BUILD_ID_CC}
)
add_dependencies(bench build_id_text)
target_include_directories(bench PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(bench PUBLIC catalog controllers mujoco::mujoco nlohmann_json::nlohmann_json
                                   Threads::Threads ${CMAKE_DL_LIBS}
                            PRIVATE OpenSSL::Crypto ZLIB::ZLIB tinyxml2::tinyxml2)
# Random123 (Philox) is header-only: librandom123-dev.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
target_include_directories(bench PRIVATE ${RANDOM123_INCLUDE_DIR})
# The headers most of bench/ includes (json in 77 of its units, Eigen, mujoco.h), compiled once.
target_precompile_headers(bench PRIVATE
  <nlohmann/json.hpp> <Eigen/Core> <mujoco/mujoco.h>
  <algorithm> <cmath> <filesystem> <map> <optional> <stdexcept> <string> <vector>)

add_subdirectory(render)

add_executable(eodbench
  cli/main.cc
  cli/list_laws.cc
  cli/params_option.cc
  cli/tuning_progress.cc
  cli/run_command.cc
  cli/metrics_command.cc
  cli/tables_command.cc
  cli/tune_command.cc
  cli/protocol_command.cc
  cli/render_command.cc
  cli/sweep_command.cc
  cli/conform_command.cc
  cli/containment_options.cc
  cli/sensitivity_command.cc
  cli/identify_command.cc
  cli/compare_command.cc
  cli/list_command.cc
)
target_link_libraries(eodbench PRIVATE bench conformance CLI11::CLI11)
# The CLI's own units parse arguments and call the library, which does the work: -O1 in Release
# (CLI11's inline code is most of their compile time; 61 -> 46 s for the 11 units here).
target_compile_options(eodbench PRIVATE $<$<CONFIG:Release>:-O1>)
target_precompile_headers(eodbench PRIVATE
  <CLI/CLI.hpp> <nlohmann/json.hpp> <filesystem> <string> <vector>)
if(TARGET bench_render)
  target_link_libraries(eodbench PRIVATE bench_render)
endif()
