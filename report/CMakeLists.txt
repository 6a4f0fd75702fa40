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
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} -DTEMPLATE=${_template} -DCSS=${_css}
          -DANSWERS=${_answers} -DANSWERS_NAME=docs/seed-answers.yaml -DSCENARIOS=${_order}
          -DSCENARIOS_DIR=${PROJECT_SOURCE_DIR}/scenarios
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${_template} ${_css} ${_answers} ${_scenario_answers} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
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
  PRIVATE robosim_warnings yaml-cpp)
robosim_layer(robosim_report report)
robosim_library(robosim_report report report)
robosim_pch(robosim_report "<nlohmann/json.hpp>" "<filesystem>" "<map>" "<string>" "<vector>" "<memory>" "<functional>" "<cmath>")
