// The MP4's colour conversion reads no further than the padding every queued frame carries: the
// frame's bytes and kRgbSourcePadding after them end at a page that may not be read (PROT_NONE),
// so a read past them is a SIGSEGV, not a silent over-read (valgrind cannot run on this machine).
#include "render/rgb_to_yuv.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

extern "C" {
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

namespace robosim::render {
namespace {

// `bytes` readable bytes that end exactly where a PROT_NONE page begins.
class GuardedBuffer {
 public:
  explicit GuardedBuffer(size_t bytes) {
    const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
    readable_ = (bytes + page - 1) / page * page;
    base_ = mmap(nullptr, readable_ + page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base_ == MAP_FAILED) throw std::runtime_error("mmap failed");
    if (mprotect(static_cast<char*>(base_) + readable_, page, PROT_NONE) != 0) throw std::runtime_error("mprotect failed");
    data_ = static_cast<uint8_t*>(base_) + (readable_ - bytes);
    total_ = readable_ + page;
  }
  ~GuardedBuffer() { munmap(base_, total_); }
  uint8_t* data() { return data_; }

 private:
  void* base_ = nullptr;
  uint8_t* data_ = nullptr;
  size_t readable_ = 0, total_ = 0;
};

void convert(int width, int height, size_t padding) {
  GuardedBuffer rgb(static_cast<size_t>(width) * height * 3 + padding);
  for (size_t i = 0; i < static_cast<size_t>(width) * height * 3; ++i) rgb.data()[i] = static_cast<uint8_t>(i * 7);
  SwsContext* sws = makeRgbToYuv420pScaler(width, height);
  AVFrame* frame = av_frame_alloc();
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = width;
  frame->height = height;
  ASSERT_GE(av_frame_get_buffer(frame, 0), 0);
  const uint8_t* src[1] = {rgb.data()};
  const int stride[1] = {3 * width};
  EXPECT_EQ(sws_scale(sws, src, stride, 0, height, frame->data, frame->linesize), height);
  av_frame_free(&frame);
  sws_freeContext(sws);
}

TEST(RgbToYuv, ReadsNoFurtherThanThePaddingAtAnyEvenWidth) {
  // Every even width from 16 to 160 (3 x width hits every residue modulo the SIMD blocks), and the
  // README's sizes.
  for (int width = 16; width <= 160; width += 2) convert(width, 48, kRgbSourcePadding);
  for (int width : {320, 642, 1280, 1282}) convert(width, 180, kRgbSourcePadding);
}

}  // namespace
}  // namespace robosim::render
