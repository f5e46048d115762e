# The control laws. Eigen only: this is the code that could run on the arm's ESP32.
# A new controller is one folder here, its .cc below, and one line in registry.cc.
add_library(controllers
  common/nominal_model.cc
  common/guards.cc
  common/parameters.cc
  replay/replay.cc
  pid/pid.cc
  rcsmc/rcsmc.cc
  abftsmc/abftsmc.cc
  computed_torque/computed_torque.cc
  registry.cc
)
target_include_directories(controllers PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/eodbench>)
target_link_libraries(controllers PUBLIC Eigen3::Eigen)
# Plugins are shared libraries that link this static library.
set_target_properties(controllers PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_precompile_headers(controllers PRIVATE
  <Eigen/Core> <array> <cmath> <span> <string> <string_view> <vector>)

# The controller contract as checks (conformance/conformance.h): for the test suite,
# `eodbench conform` and users' own tests. Eigen only. It replaces the global operator new to
# count allocations, so link it only into programs that run the checks.
add_library(conformance
  conformance/conformance.cc
  conformance/allocation_counter.cc
)
target_link_libraries(conformance PUBLIC controllers)
set_target_properties(conformance PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_precompile_headers(conformance REUSE_FROM controllers)
