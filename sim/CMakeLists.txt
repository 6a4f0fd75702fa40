# Engine layer: loading, model parameters, actuation, the closed-loop step and trials, recording.
add_library(robosim_sim SHARED
  model_loader.cc
  finite_model.cc
  model_params.cc
  actuation.cc
  simulation.cc
  recorder.cc
)
target_link_libraries(robosim_sim
  PUBLIC robosim_core
  PRIVATE robosim_warnings)
robosim_layer(robosim_sim sim)
robosim_library(robosim_sim sim sim)
robosim_pch(robosim_sim "<Eigen/Dense>" "<mujoco/mujoco.h>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
