#pragma once
// An H.264 MP4 video written frame by frame by an ffmpeg child process:
//   ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -
//          -c:v libx264 -pix_fmt yuv420p -crf CRF -movflags +faststart OUT.mp4
// Frames are RGB, 8 bits per channel, row 0 at the top (as RgbdFrame::rgb). yuv420p needs an
// even size: an odd width or height is padded by one black column/row.
//
// The constructor throws std::invalid_argument for a bad size or rate and std::runtime_error
// when ffmpeg is not on PATH (Debian package ffmpeg) or cannot start. After that, failures are
// results: AddFrame returns false once ffmpeg has stopped reading, and Close() says what
// ffmpeg reported. The destructor closes the video if Close() was not called.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

namespace marionette {

struct VideoCloseResult {
  bool ok = false;
  std::string message;  // why it failed, with ffmpeg's messages; when ok, its warnings if any
  int frames = 0;       // frames handed to ffmpeg
};

class VideoWriter {
 public:
  VideoWriter(const std::filesystem::path& mp4, int width, int height, double frames_per_second,
              int crf = 23);
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one width * height * 3 byte frame. Returns false when the frame could not be
  // written (ffmpeg exited: see Close()) or the writer is closed.
  bool AddFrame(const std::uint8_t* rgb);
  // As above; also returns false when rgb.size() != width * height * 3.
  bool AddFrame(std::span<const std::uint8_t> rgb);

  // Finishes the file. Calling it again returns the first result.
  VideoCloseResult Close();

  int width() const { return width_; }
  int height() const { return height_; }
  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Process;
  std::filesystem::path path_;
  int width_ = 0;
  int height_ = 0;
  int frames_ = 0;
  bool write_failed_ = false;
  std::unique_ptr<Process> process_;
  std::unique_ptr<VideoCloseResult> closed_;  // set by the first Close()
};

}  // namespace marionette
