add_library(robosim_sim STATIC
  model_loader.cc
  model_params.cc
  model_terms.cc
  trajectory.cc
  second_order_response.cc
  simulation.cc
  recorder.cc
)
target_link_libraries(robosim_sim
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE robosim_warnings)
