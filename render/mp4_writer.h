// H.264 / yuv420p MP4 encoding in-process (libavformat, libavcodec, libswscale).
// Frames are encoded on a worker thread so rendering and encoding overlap.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace robosim::render {

class Mp4Writer {
 public:
  // width and height must be even (yuv420p). Throws std::runtime_error.
  Mp4Writer(const std::string& path, int width, int height, int fps);
  // Finalizes (flushes the encoder and writes the trailer) if finalize() was not called.
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // rgb: width x height x 3 bytes, top row first. Copied; returns once queued.
  void addFrame(const std::vector<unsigned char>& rgb);
  // Encodes what is queued, writes the trailer, closes the file. Idempotent.
  // Rethrows any encoder error.
  void finalize();
  long framesWritten() const { return frames_; }

 private:
  struct Impl;
  void workerLoop();
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int width_, height_;
  long frames_ = 0;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<unsigned char>> queue_;
  bool closing_ = false;
  bool finalized_ = false;
  std::string error_;
  std::thread worker_;
};

}  // namespace robosim::render
