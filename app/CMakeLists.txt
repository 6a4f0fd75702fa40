# The top layer: the command line of the scenario binaries (runs, renders, writes, exit codes).
# It does not link the renderer: render_loader.cc loads the module on the first render.
add_library(robosim_app SHARED cli.cc exit_guard.cc run_watchdog.cc output_lock.cc output_transaction.cc render_loader.cc run_pipeline.cc run_request.cc
            run_status.cc summary.cc time_options.cc)
target_link_libraries(robosim_app
  PUBLIC robosim_render_api robosim_scenarios ${CMAKE_DL_LIBS}
  PRIVATE robosim_report robosim_warnings CLI11::CLI11)
target_compile_definitions(robosim_app PRIVATE ROBOSIM_RENDER_MODULE="$<TARGET_FILE:robosim_render_module>")
add_dependencies(robosim_app robosim_render_module)
robosim_layer(robosim_app app)
robosim_library(robosim_app app app)

# robosim::scenarios for an outside project: an exercise of its own (scenarios/scenario.h) with the
# standard main and command line (app/scenario_main.h), i.e. the scenario library and the app above it.
add_library(robosim_scenarios_package INTERFACE)
target_link_libraries(robosim_scenarios_package INTERFACE robosim_app robosim_scenarios)
set_target_properties(robosim_scenarios_package PROPERTIES EXPORT_NAME scenarios)
add_library(robosim::scenarios ALIAS robosim_scenarios_package)
install(TARGETS robosim_scenarios_package EXPORT robosimTargets)

# One binary for every scenario (app/scenario_main.cc picks the scenario by the name it is called
# by): build/robosim, and build/scenarios/<name> a link to it for each name of the catalog
# (scenarios/catalog.def), with build/scenarios/scenarios.txt listing them for the run command.
# Installed: bin/robosim, and libexec/robosim/scenarios/<name> the same links.
# Linked into every executable of robosim's that runs controllers: counts each thread's heap
# allocations (a plug-in's compute() that allocates is reported), and into the tests that count them.
add_library(robosim_allocation_hook OBJECT allocation_hook.cc)
target_link_libraries(robosim_allocation_hook PRIVATE robosim_core robosim_warnings)

add_executable(robosim robosim_main.cc)
target_link_libraries(robosim PRIVATE robosim_app robosim_warnings robosim_allocation_hook)
set_target_properties(robosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS robosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/scenarios)
set(_links "")
foreach(name ${ROBOSIM_SCENARIOS})
  set(_link ${PROJECT_BINARY_DIR}/scenarios/${name})
  # Remade whenever robosim is: a file left there by an older build (a binary per scenario) goes.
  add_custom_command(OUTPUT ${_link}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${_link}
    COMMAND ${CMAKE_COMMAND} -E create_symlink ../robosim ${_link}
    DEPENDS robosim
    COMMENT "build/scenarios/${name} -> robosim" VERBATIM)
  list(APPEND _links ${_link})
  file(RELATIVE_PATH _to_bin /${CMAKE_INSTALL_LIBEXECDIR}/robosim/scenarios /${CMAKE_INSTALL_BINDIR}/robosim)
  install(CODE "
    set(_dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBEXECDIR}/robosim/scenarios\")
    file(MAKE_DIRECTORY \"\${_dir}\")
    file(REMOVE \"\${_dir}/${name}\")
    file(CREATE_LINK \"${_to_bin}\" \"\${_dir}/${name}\" SYMBOLIC)
    message(STATUS \"Installing: \${_dir}/${name} -> ${_to_bin}\")" COMPONENT runtime)
endforeach()
# The links, made once; a test or tool that starts a scenario depends on this target.
add_custom_target(robosim_scenario_links ALL DEPENDS ${_links} robosim)
string(REPLACE ";" "\n" _scenario_lines "${ROBOSIM_SCENARIOS}")
file(WRITE ${PROJECT_BINARY_DIR}/scenarios/scenarios.txt "${_scenario_lines}\n")
