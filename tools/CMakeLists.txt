add_executable(render_model render_model.cc)
target_link_libraries(render_model PRIVATE robosim_render robosim_sim robosim_warnings)

add_executable(report report.cc)
target_link_libraries(report PRIVATE robosim_report robosim_warnings CLI11::CLI11)
