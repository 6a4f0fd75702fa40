add_library(robosim_controllers STATIC
  registry.cc
  task_frame_fl.cc
)
target_link_libraries(robosim_controllers
  PUBLIC robosim_sim
  PRIVATE robosim_warnings)
