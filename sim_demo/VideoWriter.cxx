#include "VideoWriter.h"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "cloudlayer/Errors.h"

namespace fs = std::filesystem;

namespace sim_demo
{
namespace
{
// A path as one single-quoted shell word.
std::string shellQuoted(const std::string& s)
{
  std::string q = "'";
  for (char c : s)
  {
    if (c == '\'')
    {
      q += "'\\''";
    }
    else
    {
      q += c;
    }
  }
  return q + "'";
}
} // namespace

std::optional<fs::path> findFfmpeg()
{
  const char* path = std::getenv("PATH");
  if (!path)
  {
    return std::nullopt;
  }
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');)
  {
    if (dir.empty())
    {
      continue;
    }
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
  }
  return std::nullopt;
}

VideoWriter::VideoWriter(const fs::path& ffmpeg, const fs::path& mp4, const fs::path& log,
  int width, int height, double fps)
  : mLog(log)
  , mWidth(width)
  , mHeight(height)
{
  // Even sizes for yuv420p: the scale filter crops nothing, it rounds the size down to even.
  std::ostringstream cmd;
  cmd << shellQuoted(ffmpeg.string()) << " -y -loglevel error -f rawvideo -pix_fmt rgb24 -s "
      << width << "x" << height << " -framerate " << fps
      << " -i - -vf \"scale=trunc(iw/2)*2:trunc(ih/2)*2\" -c:v libx264 -preset veryfast -crf 23"
      << " -pix_fmt yuv420p -movflags +faststart " << shellQuoted(mp4.string()) << " 2> "
      << shellQuoted(log.string());
  // A write to a pipe whose reader died raises SIGPIPE: make it an error return instead.
  std::signal(SIGPIPE, SIG_IGN);
  mPipe = ::popen(cmd.str().c_str(), "w");
  if (!mPipe)
  {
    throw cloudlayer::RuntimeFailure("sim_demo run: could not start ffmpeg (" + ffmpeg.string() + ")");
  }
}

VideoWriter::~VideoWriter()
{
  if (mPipe)
  {
    ::pclose(mPipe);
  }
}

void VideoWriter::write(const cloudlayer::vtk::RgbImage& frame)
{
  if (!mPipe || !mProblem.empty())
  {
    return;
  }
  if (frame.width != mWidth || frame.height != mHeight)
  {
    mProblem = "a frame of another size";
    return;
  }
  // Rows top to bottom for rawvideo.
  const std::size_t row = std::size_t(mWidth) * 3;
  mFlipped.resize(row * std::size_t(mHeight));
  for (int y = 0; y < mHeight; ++y)
  {
    std::copy_n(frame.rgb.begin() + std::ptrdiff_t(std::size_t(mHeight - 1 - y) * row), row,
      mFlipped.begin() + std::ptrdiff_t(std::size_t(y) * row));
  }
  if (std::fwrite(mFlipped.data(), 1, mFlipped.size(), mPipe) != mFlipped.size())
  {
    mProblem = "ffmpeg stopped reading frames (see " + mLog.string() + ")";
  }
}

std::string VideoWriter::finish()
{
  if (!mPipe)
  {
    return mProblem.empty() ? "ffmpeg was not running" : mProblem;
  }
  const int status = ::pclose(mPipe);
  mPipe = nullptr;
  if (!mProblem.empty())
  {
    return mProblem;
  }
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    return "ffmpeg failed (see " + mLog.string() + ")";
  }
  return {};
}

} // namespace sim_demo
