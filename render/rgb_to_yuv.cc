#include "render/rgb_to_yuv.h"

#include <stdexcept>

extern "C" {
#include <libswscale/swscale.h>
}

namespace robosim::render {

SwsContext* makeRgbToYuv420pScaler(int width, int height) {
  SwsContext* sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                   nullptr, nullptr, nullptr);
  if (!sws) throw std::runtime_error("cannot create the RGB -> YUV converter");
  return sws;
}

}  // namespace robosim::render
