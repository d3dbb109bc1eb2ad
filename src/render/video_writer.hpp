#pragma once
// Video files through an `ffmpeg` child process fed raw frames on its
// standard input: MP4 (libx264) fed yuv420p, so ffmpeg converts nothing, or
// GIF (palettegen + paletteuse in one filter graph) fed RGB. The file appears only when finish() succeeds.

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "recording/atomic_file.hpp"
#include "render/image.hpp"

namespace trike::render {

enum class VideoFormat { Mp4, Gif };

// The ffmpeg executable (TRIKE_FFMPEG, else `ffmpeg` on PATH), or nullopt.
std::optional<std::filesystem::path> find_ffmpeg();

class VideoWriter {
 public:
  // Throws RenderError when ffmpeg is missing or cannot be started.
  VideoWriter(const std::filesystem::path& out, VideoFormat format, int width, int height, double fps);
  // Without finish(): the child is stopped and the partial file removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues one frame: yuv420p bytes for Mp4 (width * height * 3 / 2), RGB
  // bytes for Gif (width * height * 3). A writer thread feeds ffmpeg so that
  // rendering and encoding overlap. Throws RenderError if ffmpeg died.
  void write(std::vector<std::uint8_t> frame);
  // Waits for ffmpeg, checks its status, moves the file into place.
  void finish();

 private:
  std::filesystem::path out_, log_;
  AtomicFile partial_;  // what ffmpeg writes, renamed to out_ by finish()
  std::size_t frame_bytes_;
  int pipe_fd_ = -1;
  int pid_ = -1;
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::vector<std::uint8_t>> queue_;
  bool closing_ = false;
  std::string error_;
  bool finished_ = false;

  void writer_loop();
  std::string ffmpeg_log() const;
  void stop_child(bool kill_child);
};

}  // namespace trike::render
