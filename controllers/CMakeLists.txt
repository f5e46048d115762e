# The control laws. Eigen only: this is the code that could run on the arm's ESP32.
# A new controller is one folder here (its .cc files are found on the next configure) and one
# entry in the bench's catalog, bench/catalog/control_laws.cc. conformance/ is not a law.
file(GLOB controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
list(FILTER controller_sources EXCLUDE REGEX "/conformance/")
add_library(controllers ${controller_sources})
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
