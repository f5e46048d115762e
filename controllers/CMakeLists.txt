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
target_include_directories(controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(controllers PUBLIC Eigen3::Eigen)
