#include "render/plplot_page.h"

#include "render/png_writer.h"

namespace robosim::render {

std::string plplotText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '#') out += "##";
    else out += c;
  }
  return out;
}

void writePlplotPage(const std::string& path, const std::vector<unsigned char>& rgba, int width, int height) {
  std::vector<unsigned char> rgb(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0, n = static_cast<size_t>(width) * height; i < n; ++i) {
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
  }
  writePng(path, rgb, width, height);
}

}  // namespace robosim::render
