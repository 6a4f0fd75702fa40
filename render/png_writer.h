// PNG files through libpng.
#pragma once

#include <string>
#include <vector>

namespace robosim::render {

// rgb: width x height x 3 bytes, top row first. Throws std::runtime_error on failure.
void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

// Reads an 8-bit RGB/RGBA PNG (for tests): returns rgb top row first, sets width/height.
std::vector<unsigned char> readPng(const std::string& path, int& width, int& height);

}  // namespace robosim::render
