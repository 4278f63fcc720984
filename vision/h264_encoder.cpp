#include "vision/h264_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"

extern char** environ;

namespace skjump {
namespace {

std::string Number(double value) {
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

H264Encoder::H264Encoder(const std::filesystem::path& out, double fps, cv::Size size, const std::string& preset, int crf)
    : out_(out), size_(size) {
  int sockets[2];
  char log_template[] = "/tmp/skjump-ffmpeg-XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd >= 0 && socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) == 0) {
    log_ = log_template;
    std::vector<std::string> args = {
        "ffmpeg", "-nostdin", "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "bgr24",
        "-s", std::to_string(size.width) + "x" + std::to_string(size.height), "-r", Number(fps), "-i", "pipe:0",
        "-an", "-c:v", "libx264", "-preset", preset, "-pix_fmt", "yuv420p", "-movflags", "+faststart",
        "-f", "mp4", out.string()};
    if (crf >= 0) args.insert(args.end() - 3, {"-crf", std::to_string(crf)});
    std::vector<char*> argv;
    for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
    posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
    posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
    pid_t pid = -1;
    const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(sockets[1]);
    close(log_fd);
    if (spawned == 0) {
      pid_ = pid;
      socket_ = sockets[0];
      shutdown(socket_, SHUT_RD);
      description_ = "ffmpeg libx264 preset " + preset + (crf >= 0 ? " crf " + std::to_string(crf) : "");
      return;
    }
    close(sockets[0]);
  } else if (log_fd >= 0) {
    close(log_fd);
  }
  if (!log_.empty()) std::remove(log_.c_str());
  log_.clear();
  fallback_ = std::make_unique<cv::VideoWriter>(out.string(), cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
  if (!fallback_->isOpened())
    throw InputError(out.string(), "", "cannot be written as H.264 video (no ffmpeg program, and OpenCV's writer failed)",
                     "install ffmpeg (Debian package ffmpeg)");
  description_ = "OpenCV VideoWriter (x264 medium)";
}

void H264Encoder::Write(const cv::Mat& bgr) {
  if (fallback_) {
    fallback_->write(bgr);
    return;
  }
  if (socket_ < 0) throw InputError(out_.string(), "", "is already closed");
  if (bgr.size() != size_ || bgr.type() != CV_8UC3)
    throw InputError(out_.string(), "", "got a frame of another size or type than the video's");
  const cv::Mat frame = bgr.isContinuous() ? bgr : bgr.clone();
  const char* data = reinterpret_cast<const char*>(frame.data);
  size_t left = frame.total() * frame.elemSize();
  while (left > 0) {
    const ssize_t sent = send(socket_, data, left, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) {
      close(socket_);
      socket_ = -1;
      Close();  // throws with ffmpeg's message
      throw InputError(out_.string(), "", "ffmpeg stopped reading frames", "see ffmpeg's message above");
    }
    data += sent;
    left -= static_cast<size_t>(sent);
  }
}

void H264Encoder::Close() {
  if (fallback_) {
    fallback_->release();
    fallback_.reset();
    return;
  }
  if (pid_ < 0) return;
  if (socket_ >= 0) close(socket_);
  socket_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const std::string message = ReadText(log_);
  std::remove(log_.c_str());
  log_.clear();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(out_.string(), "", "ffmpeg could not encode the video: " + message.substr(0, 400),
                     "check that ffmpeg has the libx264 encoder");
}

H264Encoder::~H264Encoder() {
  if (fallback_) fallback_->release();
  if (pid_ >= 0) {
    if (socket_ >= 0) close(socket_);
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  if (!log_.empty()) std::remove(log_.c_str());
}

}  // namespace skjump
