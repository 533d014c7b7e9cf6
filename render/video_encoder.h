#pragma once
// H.264 MP4 through an ffmpeg child process fed raw RGB frames over a socket. ffmpeg's libx264 is
// the best-kept H.264 encoder on Debian and a pipe costs ~3 ms per 720p frame (docs/design.md sec. 7),
// so linking libav would add API churn for no speed. The file is written under a temporary name
// next to the target and renamed only when ffmpeg finished cleanly: no partial videos, ever.
#include <sys/types.h>

#include <string>

#include "render/video_settings.h"

namespace gs::render {

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws FlagError("--video", ...) when the path cannot be written or is not
  // a .mp4 name, std::runtime_error when ffmpeg cannot be started.
  VideoEncoder(const std::string& path, int width, int height, double fps, Quality quality);
  ~VideoEncoder();  // abort() unless finish() succeeded
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void write(const unsigned char* rgb);  // one frame, rows top-down; throws if ffmpeg died
  void finish();                         // flush, wait for ffmpeg, rename into place; throws on failure
  void abort();                          // stop ffmpeg and delete the temporary file

  long frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string lastLogLine() const;
  std::string path_, tmp_, log_;
  size_t frameBytes_;
  int fd_ = -1;
  pid_t pid_ = -1;
  long frames_ = 0;
  bool done_ = false;
};

}  // namespace gs::render
