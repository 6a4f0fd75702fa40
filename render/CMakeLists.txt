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
