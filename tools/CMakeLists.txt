# Installed in libexec/robosim/ with links bin/robosim-report, bin/robosim-render-model and bin/robosim-sweep.
add_executable(render_model render_model.cc)
target_link_libraries(render_model PRIVATE robosim_render robosim_sim robosim_warnings)

add_executable(report report.cc)
target_link_libraries(report PRIVATE robosim_report robosim_warnings CLI11::CLI11)

set_target_properties(render_model report PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS render_model report RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/robosim COMPONENT runtime)
# robosim-new: a controller or scenario project from the installed templates.
install(PROGRAMS robosim-new DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT development)
foreach(tool report render_model sweep)
  string(REPLACE "_" "-" _bin_name "robosim-${tool}")
  file(RELATIVE_PATH _to_tool /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBEXECDIR}/robosim/${tool})
  install(CODE "
    set(_link \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${_bin_name}\")
    file(REMOVE \"\${_link}\")
    file(CREATE_LINK \"${_to_tool}\" \"\${_link}\" SYMBOLIC)
    message(STATUS \"Installing: \${_link} -> ${_to_tool}\")" COMPONENT runtime)
endforeach()

# sweep: many runs of one scenario in one process (docs/user/sweeps.md).
add_executable(sweep sweep.cc)
target_link_libraries(sweep PRIVATE robosim_sweep robosim_report robosim_warnings CLI11::CLI11 robosim_allocation_hook)
target_compile_definitions(sweep PRIVATE ROBOSIM_VERSION="${PROJECT_VERSION}")
set_target_properties(sweep PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS sweep RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/robosim COMPONENT runtime)
