// Specification of VideoWriter: frames piped to ffmpeg become an H.264 MP4. Skips when ffmpeg
// is not installed; the frame checks use ffprobe when it is.

#include "marionette/report/video_writer.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace marionette {
namespace {

std::filesystem::path FreshDirectory(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("marionette_video_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// ffprobe's "width,height,frames" of the first video stream, or "" without ffprobe.
std::string Probe(const std::filesystem::path& mp4) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames -of csv=p=0 '" +
      mp4.string() + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string output;
  std::array<char, 256> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) output += buffer.data();
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return output;
}

bool HasFfprobe() { return std::system("command -v ffprobe > /dev/null 2>&1") == 0; }

// A moving gradient, row 0 at the top.
std::vector<std::uint8_t> SyntheticFrame(int width, int height, int index) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      std::uint8_t* pixel = rgb.data() + (static_cast<std::size_t>(v) * width + u) * 3;
      pixel[0] = static_cast<std::uint8_t>((u + 4 * index) * 255 / (width + 120));
      pixel[1] = static_cast<std::uint8_t>(v * 255 / height);
      pixel[2] = static_cast<std::uint8_t>(index * 8);
    }
  }
  return rgb;
}

std::unique_ptr<VideoWriter> OpenOrSkip(const std::filesystem::path& mp4, int width, int height) {
  try {
    return std::make_unique<VideoWriter>(mp4, width, height, 30.0);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("not on PATH") != std::string::npos) return nullptr;
    throw;
  }
}

TEST(VideoWriter, ThirtyFramesMakeAnMp4OfThirtyFrames) {
  const auto mp4 = FreshDirectory("thirty") / "video.mp4";
  auto video = OpenOrSkip(mp4, 160, 120);
  if (!video) GTEST_SKIP() << "ffmpeg is not on PATH";
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(video->AddFrame(SyntheticFrame(160, 120, i).data()));
  const VideoCloseResult result = video->Close();
  EXPECT_TRUE(result.ok) << result.message;
  EXPECT_EQ(result.frames, 30);
  ASSERT_TRUE(std::filesystem::exists(mp4));
  EXPECT_GT(std::filesystem::file_size(mp4), 1000u);
  if (!HasFfprobe()) GTEST_SKIP() << "ffprobe is not on PATH; frame count not checked";
  EXPECT_EQ(Probe(mp4), "160,120,30");
}

TEST(VideoWriter, PadsOddSizeToEven) {
  const auto mp4 = FreshDirectory("odd") / "odd.mp4";
  auto video = OpenOrSkip(mp4, 63, 47);
  if (!video) GTEST_SKIP() << "ffmpeg is not on PATH";
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(video->AddFrame(SyntheticFrame(63, 47, i)));
  EXPECT_TRUE(video->Close().ok);
  if (!HasFfprobe()) GTEST_SKIP() << "ffprobe is not on PATH";
  EXPECT_EQ(Probe(mp4), "64,48,5");
}

TEST(VideoWriter, DestructorFinishesTheFile) {
  const auto mp4 = FreshDirectory("destructor") / "video.mp4";
  {
    auto video = OpenOrSkip(mp4, 32, 32);
    if (!video) GTEST_SKIP() << "ffmpeg is not on PATH";
    for (int i = 0; i < 3; ++i) video->AddFrame(SyntheticFrame(32, 32, i).data());
  }
  if (!HasFfprobe()) GTEST_SKIP() << "ffprobe is not on PATH";
  EXPECT_EQ(Probe(mp4), "32,32,3");
}

TEST(VideoWriter, RejectsFrameOfWrongSize) {
  auto video = OpenOrSkip(FreshDirectory("wrong_size") / "video.mp4", 32, 32);
  if (!video) GTEST_SKIP() << "ffmpeg is not on PATH";
  EXPECT_FALSE(video->AddFrame(SyntheticFrame(16, 16, 0)));
  EXPECT_TRUE(video->AddFrame(SyntheticFrame(32, 32, 0)));
  EXPECT_TRUE(video->Close().ok);
  EXPECT_FALSE(video->AddFrame(SyntheticFrame(32, 32, 1)));  // closed
}

TEST(VideoWriter, CloseReportsWhyFfmpegFailed) {
  auto video = OpenOrSkip("/proc/marionette/video.mp4", 64, 64);
  if (!video) GTEST_SKIP() << "ffmpeg is not on PATH";
  const std::vector<std::uint8_t> frame = SyntheticFrame(64, 64, 0);
  for (int i = 0; i < 30 && video->AddFrame(frame.data()); ++i) {
  }
  const VideoCloseResult result = video->Close();
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.message.find("/proc/marionette/video.mp4"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("ffmpeg exit code"), std::string::npos) << result.message;
  EXPECT_EQ(video->Close().message, result.message);  // closing again repeats the result
}

TEST(VideoWriter, RejectsBadSizeAndRate) {
  EXPECT_THROW(VideoWriter("x.mp4", 0, 10, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter("x.mp4", 10, 10, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
