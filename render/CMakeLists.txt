# Offscreen rendering (OSMesa), PNG, MP4 and plots; builds on core.
add_library(robosim_render STATIC
  osmesa_context.cc
  scene_renderer.cc
  png_writer.cc
  mp4_writer.cc
  rgb_to_yuv.cc
  line_plot.cc
)
target_link_libraries(robosim_render
  PUBLIC robosim_core
  PRIVATE robosim_warnings PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PLPLOT PNG::PNG Threads::Threads)
robosim_layer(robosim_render render)

# Drawing a scenario's run: above the scenarios layer.
add_library(robosim_run_render STATIC run_renderer.cc)
target_link_libraries(robosim_run_render
  PUBLIC robosim_render robosim_scenarios
  PRIVATE robosim_warnings)

# The renderer module the binaries load when they draw (render_module.h says why): the run renderer
# and the layers under it, linked in; its own references bind to its own copies (-Bsymbolic), and
# only its entry point is exported (the archives' symbols are hidden).
add_library(robosim_render_module MODULE render_module.cc)
target_link_libraries(robosim_render_module PRIVATE robosim_run_render robosim_warnings)
target_link_options(robosim_render_module PRIVATE -Wl,-Bsymbolic -Wl,--exclude-libs,ALL)

# The renderer's interface without its libraries, for the loader (app/render_loader.cc).
add_library(robosim_render_api INTERFACE)
target_include_directories(robosim_render_api INTERFACE ${CMAKE_BINARY_DIR}/include_roots/render)
target_link_libraries(robosim_render_api INTERFACE robosim_scenarios)
