# Closed forms derived by hand: Eigen only. A shared library linked with --no-undefined, so a
# call into MuJoCo (or any other layer) fails the build: a check can never compare MuJoCo with itself.
add_library(robosim_reference SHARED
  rp_planar.cc
  dh.cc
  polar2r.cc
  dh_lagrangian.cc
  nao_left_arm.cc
  second_order_response.cc
  linear_system.cc
  mass_pulley.cc
  planar_chain.cc
  min_time.cc
  spatial4r.cc
)
target_link_libraries(robosim_reference PUBLIC Eigen3::Eigen PRIVATE robosim_warnings)
target_link_options(robosim_reference PRIVATE -Wl,--no-undefined)
robosim_layer(robosim_reference scenarios/reference)
robosim_library(robosim_reference scenarios/reference reference)
robosim_pch(robosim_reference "<Eigen/Dense>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
