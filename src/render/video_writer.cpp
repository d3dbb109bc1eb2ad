#include "render/video_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/offscreen_context.hpp"

extern char** environ;

namespace trike::render {
namespace fs = std::filesystem;

std::optional<fs::path> find_ffmpeg() {
  if (const char* env = std::getenv("TRIKE_FFMPEG"); env && *env)
    return ::access(env, X_OK) == 0 ? std::optional<fs::path>(env) : std::nullopt;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

VideoWriter::VideoWriter(const fs::path& out, VideoFormat format, int width, int height, double fps)
    : out_(out),
      partial_(out),
      frame_bytes_(static_cast<std::size_t>(width) * height * 3 / (format == VideoFormat::Mp4 ? 2 : 1)) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg)
    throw RenderError("ffmpeg not found on PATH: install Debian's ffmpeg to write " + out.string() +
                      " (PNG frames need no ffmpeg: --out DIR/)");
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  log_ = dir / ("." + out.filename().string() + ".ffmpeg.log");

  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args{ffmpeg->string(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                "-f", "rawvideo", "-pix_fmt", format == VideoFormat::Mp4 ? "yuv420p" : "rgb24", "-s", size, "-framerate", rate, "-i", "pipe:0"};
  if (format == VideoFormat::Mp4) {
    // veryfast: about twice the speed of the default preset for a few percent
    // more bytes (superfast costs 15 % less CPU and writes 2.3x the bytes);
    // crf 20 keeps thin lines and text clean. x264 chooses its threads: one
    // thread saves CPU on the top view but makes the chase view (19 MB of
    // motion) wait for the encoder, 53 s instead of 37 s on 2 cores.
    for (const char* a : {"-c:v", "libx264", "-preset", "veryfast", "-tune", "animation", "-crf", "20", "-pix_fmt",
                          "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One pass: palettegen sees every frame, paletteuse maps them to it.
    for (const char* a : {"-filter_complex",
                          "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=bayer:bayer_scale=4",
                          "-loop", "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.push_back(partial_.temporary().string());

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw RenderError(std::string("pipe: ") + std::strerror(errno));
  // Large pipe: a whole frame or more in flight.
  ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw RenderError("cannot start " + ffmpeg->string() + ": " + std::strerror(rc));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
  writer_ = std::thread([this] { writer_loop(); });
}

void VideoWriter::writer_loop() {
  // A dead ffmpeg must surface as EPIPE here, not as a process-killing SIGPIPE.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  while (true) {
    std::vector<std::uint8_t> frame;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) break;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    cv_.notify_all();
    const std::uint8_t* p = frame.data();
    std::size_t left = frame.size();
    while (left > 0) {
      const ssize_t n = ::write(pipe_fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        std::lock_guard lock(mutex_);
        error_ = std::string("writing frames to ffmpeg failed: ") + std::strerror(errno);
        queue_.clear();
        closing_ = true;
        cv_.notify_all();
        return;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
}

void VideoWriter::write(std::vector<std::uint8_t> frame) {
  if (frame.size() != frame_bytes_) throw RenderError("video frame of the wrong size");
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return queue_.size() < 2 || !error_.empty(); });
  if (!error_.empty()) throw RenderError(error_ + "\n" + ffmpeg_log());
  queue_.push_back(std::move(frame));
  cv_.notify_all();
}

std::string VideoWriter::ffmpeg_log() const {
  std::ifstream in(log_);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.empty() ? std::string() : "ffmpeg: " + text;
}

void VideoWriter::stop_child(bool kill_child) {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    if (kill_child) queue_.clear();
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (pipe_fd_ >= 0) ::close(pipe_fd_), pipe_fd_ = -1;
  if (pid_ > 0 && kill_child) ::kill(pid_, SIGTERM);
}

void VideoWriter::finish() {
  stop_child(false);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  finished_ = true;
  const std::string log = ffmpeg_log();
  std::error_code ec;
  if (!error_.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    partial_.discard();
    fs::remove(log_, ec);
    throw RenderError((error_.empty() ? "ffmpeg failed writing " + out_.string() : error_) +
                      (log.empty() ? "" : "\n" + log));
  }
  fs::remove(log_, ec);
  try {
    partial_.commit();
  } catch (const std::runtime_error& e) {
    throw RenderError("cannot move the video into place at " + out_.string() + ": " + e.what());
  }
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  stop_child(true);
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  partial_.discard();
  std::error_code ec;
  fs::remove(log_, ec);
}

}  // namespace trike::render
