// The MP4's colour conversion: RGB24 frames (top row first, 3 x width bytes a row) to yuv420p at
// the same size, by libswscale's bilinear scaler.
#pragma once

#include <cstddef>

struct SwsContext;

namespace robosim::render {

// sws_scale reads its source in SIMD blocks of up to 32 bytes, past the last row's end when
// 3 x width is not a multiple of the block: every source frame is followed by this many bytes
// it may read (tests/render/rgb_to_yuv_test.cc puts a guard page right after them).
constexpr std::size_t kRgbSourcePadding = 64;

// The scaler (free with sws_freeContext). Throws std::runtime_error if libswscale refuses.
SwsContext* makeRgbToYuv420pScaler(int width, int height);

}  // namespace robosim::render
