# The HTML report of runs (out/NAME/report.html, out/index.html): reads summary.json files and
# docs/seed-answers.yaml; depends on none of the simulator's layers (nlohmann-json, yaml-cpp and
# kainjow-mustache only), so a page can be rebuilt from an out/ folder alone.
find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)

set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cc)
set(_template ${CMAKE_CURRENT_SOURCE_DIR}/templates/report.mustache)
set(_css ${CMAKE_CURRENT_SOURCE_DIR}/templates/report.css)
set(_answers ${PROJECT_SOURCE_DIR}/docs/seed-answers.yaml)
string(REPLACE ";" "," _order "${ROBOSIM_SCENARIOS}")
set(_scenario_answers "")
foreach(name ${ROBOSIM_SCENARIOS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/scenarios/${name}/seed_answers.yaml)
    list(APPEND _scenario_answers ${PROJECT_SOURCE_DIR}/scenarios/${name}/seed_answers.yaml)
  endif()
endforeach()
# The interactive plots: uPlot from npm (report/web, pinned by its package-lock.json; `npm ci` there,
# which scripts/install-deps.sh runs), inlined into every page with report/templates/plots.js.
# Without it the build still works and the pages show the PNGs only (said here and on the page).
set(_plots_js ${CMAKE_CURRENT_SOURCE_DIR}/templates/plots.js)
set(_uplot_dir ${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/uplot/dist)
set(_uplot_js ${_uplot_dir}/uPlot.iife.min.js)
set(_uplot_css ${_uplot_dir}/uPlot.min.css)
set(_uplot_depends ${_uplot_js} ${_uplot_css})
if(NOT EXISTS ${_uplot_js} OR NOT EXISTS ${_uplot_css})
  message(WARNING "uPlot is not installed in report/web/node_modules (run `npm ci` there, or "
                  "bash scripts/install-deps.sh, then cmake again): the report pages get no interactive plots")
  set(_uplot_js "")
  set(_uplot_css "")
  set(_uplot_depends "")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/package-lock.json)
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} -DTEMPLATE=${_template} -DCSS=${_css}
          -DPLOTS_JS=${_plots_js} -DUPLOT_JS=${_uplot_js} -DUPLOT_CSS=${_uplot_css}
          -DANSWERS=${_answers} -DANSWERS_NAME=docs/seed-answers.yaml -DSCENARIOS=${_order}
          -DSCENARIOS_DIR=${PROJECT_SOURCE_DIR}/scenarios
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${_template} ${_css} ${_plots_js} ${_uplot_depends} ${_answers} ${_scenario_answers} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the report's template, CSS and the seed answers"
  VERBATIM)

add_library(robosim_report SHARED
  seed_answers.cc
  printed_comparison.cc
  value_format.cc
  run_folder.cc
  page_data.cc
  mustache_data.cc
  atomic_file.cc
  html_report.cc
  ${_embedded}
)
target_include_directories(robosim_report SYSTEM PUBLIC ${KAINJOW_MUSTACHE_INCLUDE_DIR})
target_link_libraries(robosim_report
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE robosim_core robosim_warnings yaml-cpp)
robosim_layer(robosim_report report)
robosim_library(robosim_report report report)
robosim_pch(robosim_report "<nlohmann/json.hpp>" "<filesystem>" "<map>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
