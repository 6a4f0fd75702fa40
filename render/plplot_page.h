// What the PLplot drawings (line_plot.cc, heatmap.cc) share: text as PLplot reads it, and the RGBA
// page memcairo draws into, written as a PNG (PLplot's file drivers do not report a failed write).
#pragma once

#include <string>
#include <vector>

namespace robosim::render {

// PLplot interprets '#' as an escape character: "##" draws one.
std::string plplotText(const std::string& s);
// The page (width x height x 4 bytes, RGBA) as an RGB PNG. Throws std::runtime_error naming the file.
void writePlplotPage(const std::string& path, const std::vector<unsigned char>& rgba, int width, int height);

}  // namespace robosim::render
