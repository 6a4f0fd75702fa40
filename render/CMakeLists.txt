add_library(robosim_render STATIC
  osmesa_context.cc
  scene_renderer.cc
  png_writer.cc
  mp4_writer.cc
  line_plot.cc
)
target_link_libraries(robosim_render
  PUBLIC robosim_sim
  PRIVATE robosim_warnings PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PLPLOT PNG::PNG Threads::Threads)
