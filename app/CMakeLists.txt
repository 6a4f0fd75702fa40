# The top layer: the command line of the scenario binaries (runs, renders, writes, exit codes).
# It does not link the renderer: render_loader.cc loads the module on the first render.
add_library(robosim_app STATIC cli.cc output_lock.cc output_transaction.cc render_loader.cc run_status.cc)
target_link_libraries(robosim_app
  PUBLIC robosim_render_api robosim_scenarios ${CMAKE_DL_LIBS}
  PRIVATE robosim_report robosim_warnings CLI11::CLI11)
target_compile_definitions(robosim_app PRIVATE ROBOSIM_RENDER_MODULE="$<TARGET_FILE:robosim_render_module>")
add_dependencies(robosim_app robosim_render_module)
robosim_layer(robosim_app app)

# One binary for every scenario (app/scenario_main.cc picks the scenario by the name it is called
# by): build/robosim, and build/scenarios/<name> a link to it for each name of the catalog
# (scenarios/catalog.def), with build/scenarios/scenarios.txt listing them for the run command.
add_executable(robosim scenario_main.cc)
target_link_libraries(robosim PRIVATE robosim_app robosim_warnings)
set_target_properties(robosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/scenarios)
set(_links "")
foreach(name ${ROBOSIM_SCENARIOS})
  set(_link ${CMAKE_BINARY_DIR}/scenarios/${name})
  # Remade whenever robosim is: a file left there by an older build (a binary per scenario) goes.
  add_custom_command(OUTPUT ${_link}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${_link}
    COMMAND ${CMAKE_COMMAND} -E create_symlink ../robosim ${_link}
    DEPENDS robosim
    COMMENT "build/scenarios/${name} -> robosim" VERBATIM)
  list(APPEND _links ${_link})
endforeach()
# The links, made once; a test or tool that starts a scenario depends on this target.
add_custom_target(robosim_scenario_links ALL DEPENDS ${_links} robosim)
string(REPLACE ";" "\n" _scenario_lines "${ROBOSIM_SCENARIOS}")
file(WRITE ${CMAKE_BINARY_DIR}/scenarios/scenarios.txt "${_scenario_lines}\n")
