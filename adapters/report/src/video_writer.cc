#include "marionette/report/video_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "subprocess.h"

namespace marionette {

struct VideoWriter::Process {
  explicit Process(const std::vector<std::string>& argv) : child(argv) {}
  internal::PipedProcess child;
};

VideoWriter::VideoWriter(const std::filesystem::path& mp4, int width, int height,
                         double frames_per_second, int crf)
    : path_(mp4), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::invalid_argument("VideoWriter " + mp4.string() + ": frame size " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " out of range, expected 1 .. 16384");
  }
  if (!std::isfinite(frames_per_second) || frames_per_second <= 0.0 || frames_per_second > 1000.0) {
    throw std::invalid_argument("VideoWriter " + mp4.string() + ": frame rate " +
                                std::to_string(frames_per_second) + " out of range (0, 1000]");
  }
  if (crf < 0 || crf > 51) {
    throw std::invalid_argument("VideoWriter " + mp4.string() + ": crf " + std::to_string(crf) +
                                " out of range 0 .. 51");
  }
  if (internal::FindExecutable("ffmpeg").empty()) {
    throw std::runtime_error("VideoWriter: cannot write " + mp4.string() +
                             ": ffmpeg is not on PATH (Debian package ffmpeg)");
  }
  if (mp4.has_parent_path()) {
    std::error_code ignored;
    std::filesystem::create_directories(mp4.parent_path(), ignored);
  }
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", frames_per_second);
  std::vector<std::string> argv = {
      "ffmpeg",    "-y",
      "-loglevel", "error",
      "-f",        "rawvideo",
      "-pix_fmt",  "rgb24",
      "-s",        std::to_string(width) + "x" + std::to_string(height),
      "-r",        rate,
      "-i",        "-"};
  if (width % 2 != 0 || height % 2 != 0) {
    argv.insert(argv.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  argv.insert(argv.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", std::to_string(crf),
                           "-movflags", "+faststart", mp4.string()});
  process_ = std::make_unique<Process>(argv);
}

VideoWriter::~VideoWriter() {
  if (process_ != nullptr) Close();
}

VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    if (process_ != nullptr) Close();
    path_ = std::move(other.path_);
    width_ = other.width_;
    height_ = other.height_;
    frames_ = other.frames_;
    write_failed_ = other.write_failed_;
    process_ = std::move(other.process_);
    closed_ = std::move(other.closed_);
  }
  return *this;
}

bool VideoWriter::AddFrame(const std::uint8_t* rgb) {
  if (process_ == nullptr || write_failed_ || rgb == nullptr) return false;
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 3;
  if (!process_->child.Write(rgb, bytes)) {
    write_failed_ = true;
    return false;
  }
  ++frames_;
  return true;
}

bool VideoWriter::AddFrame(std::span<const std::uint8_t> rgb) {
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3) return false;
  return AddFrame(rgb.data());
}

VideoCloseResult VideoWriter::Close() {
  if (closed_ != nullptr) return *closed_;
  VideoCloseResult result;
  result.frames = frames_;
  if (process_ == nullptr) {
    result.message = "VideoWriter: not open";
    return result;
  }
  const internal::ProcessResult finished = process_->child.Finish();
  process_.reset();
  std::error_code error;
  const auto size = std::filesystem::file_size(path_, error);
  result.ok = finished.exit_code == 0 && !write_failed_ && frames_ > 0 && !error && size > 0;
  if (!result.ok) {
    result.message = "VideoWriter: " + path_.string() + ": ffmpeg exit code " +
                     std::to_string(finished.exit_code) + ", " + std::to_string(frames_) +
                     " frames" + (write_failed_ ? ", ffmpeg stopped reading frames" : "") +
                     (finished.output.empty() ? "" : ": " + finished.output);
  } else {
    result.message = finished.output;  // warnings, if any
  }
  closed_ = std::make_unique<VideoCloseResult>(result);
  return result;
}

}  // namespace marionette
