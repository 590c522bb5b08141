#pragma once
// The MP4 of a run (issue #6): every frame piped as raw RGB into ffmpeg (H.264, yuv420p) when
// ffmpeg is installed. Nothing here decides anything about the picture; it only carries frames.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "cloudlayer/vtk/ImageIO.h"

namespace sim_demo
{

/// The ffmpeg executable on PATH, if any.
std::optional<std::filesystem::path> findFfmpeg();

class VideoWriter
{
public:
  /// Starts `ffmpeg` writing `mp4` from frames of `width` x `height` at `fps` frames a second;
  /// its messages go to `log`. Throws cloudlayer::RuntimeFailure when it cannot be started.
  VideoWriter(const std::filesystem::path& ffmpeg, const std::filesystem::path& mp4,
    const std::filesystem::path& log, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends a frame (sRGB codes, rows bottom to top as read back). After a failure (ffmpeg
  /// ended early) frames are dropped and finish() says why.
  void write(const cloudlayer::vtk::RgbImage& frame);
  /// Closes the pipe and waits for ffmpeg: empty when the MP4 was written, else the reason.
  std::string finish();

private:
  std::FILE* mPipe = nullptr;
  std::filesystem::path mLog;
  int mWidth = 0;
  int mHeight = 0;
  std::string mProblem;
  std::string mFlipped;
};

} // namespace sim_demo
