# Offscreen rendering (OSMesa), PNG, MP4 and plots; builds on core.
add_library(robosim_render SHARED
  osmesa_context.cc
  scene_renderer.cc
  frame_layers.cc
  line_simplify.cc
  png_writer.cc
  mp4_writer.cc
  rgb_to_yuv.cc
  line_plot.cc
  plot_data.cc
  heatmap.cc
  plplot_page.cc
)
target_link_libraries(robosim_render
  PUBLIC robosim_core nlohmann_json::nlohmann_json
  PRIVATE robosim_warnings PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PLPLOT PNG::PNG Threads::Threads)
robosim_layer(robosim_render render)
robosim_library(robosim_render render render)

# Drawing a scenario's run: above the scenarios layer.
add_library(robosim_run_render SHARED run_renderer.cc run_plots.cc)
target_link_libraries(robosim_run_render
  PUBLIC robosim_render robosim_scenarios
  PRIVATE robosim_warnings)
set_target_properties(robosim_run_render PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
install(TARGETS robosim_run_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)

# The renderer module the binaries load when they draw (render_module.h says why): its entry point over
# the run renderer, which brings OSMesa, LLVM and FFmpeg. Installed in lib/robosim/ (the loader finds it
# there beside the libraries, app/render_loader.cc).
add_library(robosim_render_module MODULE render_module.cc)
target_link_libraries(robosim_render_module PRIVATE robosim_run_render robosim_warnings)
set_target_properties(robosim_render_module PROPERTIES INSTALL_RPATH "$ORIGIN/..")
install(TARGETS robosim_render_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/robosim COMPONENT runtime)

# The renderer's interface without its libraries, for the loader (app/render_loader.cc).
add_library(robosim_render_api INTERFACE)
target_include_directories(robosim_render_api INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include_roots/render>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/robosim>)
target_link_libraries(robosim_render_api INTERFACE robosim_scenarios)
set_target_properties(robosim_render_api PROPERTIES EXPORT_NAME render_api)
install(TARGETS robosim_render_api EXPORT robosimTargets)
