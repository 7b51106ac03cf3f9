#include "subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

extern char** environ;

namespace marionette::internal {
namespace {

std::string ErrnoText(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

}  // namespace

std::filesystem::path FindExecutable(std::string_view name) {
  if (name.find('/') != std::string_view::npos) {
    return ::access(std::string(name).c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                                          : std::filesystem::path();
  }
  const char* path_env = std::getenv("PATH");
  const std::string_view path = path_env != nullptr ? path_env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = path.find(':', begin);
    if (end == std::string_view::npos) end = path.size();
    const std::string_view directory = path.substr(begin, end - begin);
    const std::filesystem::path candidate =
        std::filesystem::path(directory.empty() ? "." : std::string(directory)) / name;
    struct stat info;
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    begin = end + 1;
  }
  return {};
}

PipedProcess::PipedProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("PipedProcess: empty command");
  const std::filesystem::path program = FindExecutable(argv[0]);
  if (program.empty()) {
    const char* path_env = std::getenv("PATH");
    throw std::runtime_error("'" + argv[0] + "' is not on PATH (" +
                             (path_env != nullptr ? path_env : "unset") + ")");
  }

  // Output file: created, then unlinked at once, so that it vanishes with the last descriptor.
  std::string output_template =
      (std::filesystem::temp_directory_path() / "marionette_child_XXXXXX").string();
  output_fd_ = ::mkostemp(output_template.data(), O_CLOEXEC);
  if (output_fd_ < 0) throw std::runtime_error(ErrnoText("mkostemp " + output_template, errno));
  ::unlink(output_template.c_str());

  int stdin_pipe[2];
  if (::pipe2(stdin_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(output_fd_);
    throw std::runtime_error(ErrnoText("pipe2", error));
  }

  // The child gets the pipe as stdin and the output file as stdout and stderr; every other
  // descriptor of ours is close-on-exec.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdin_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_fd_, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_fd_, STDERR_FILENO);
  std::vector<char*> child_argv;
  for (const std::string& argument : argv)
    child_argv.push_back(const_cast<char*>(argument.c_str()));
  child_argv.push_back(nullptr);
  // The child starts with no signals blocked and SIGPIPE at its default, whatever this
  // thread has set.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t no_signals, pipe_signal;
  sigemptyset(&no_signals);
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  posix_spawnattr_setsigmask(&attributes, &no_signals);
  posix_spawnattr_setsigdefault(&attributes, &pipe_signal);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawn_error =
      ::posix_spawn(&pid, program.c_str(), &actions, &attributes, child_argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(stdin_pipe[0]);
  if (spawn_error != 0) {
    ::close(stdin_pipe[1]);
    ::close(output_fd_);
    throw std::runtime_error(ErrnoText("cannot start " + program.string(), spawn_error));
  }
  pid_ = pid;
  stdin_fd_ = stdin_pipe[1];
}

PipedProcess::~PipedProcess() {
  if (!finished()) Finish();
}

bool PipedProcess::Write(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  // A write to a pipe whose reader has gone raises SIGPIPE, which would end this process: block
  // it on this thread during the write and swallow it if it was raised here.
  sigset_t pipe_signal, old_mask, pending;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old_mask);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE);

  const auto* bytes = static_cast<const char*>(data);
  bool ok = true;
  while (size > 0) {
    const ssize_t written = ::write(stdin_fd_, bytes, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    bytes += written;
    size -= static_cast<std::size_t>(written);
  }

  if (!ok && !was_pending) {
    const timespec no_wait = {0, 0};
    while (sigtimedwait(&pipe_signal, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  if (!ok) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  return ok;
}

ProcessResult PipedProcess::Finish() {
  ProcessResult result;
  if (finished()) return result;
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  result.exit_code = WIFEXITED(status)     ? WEXITSTATUS(status)
                     : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                           : -1;
  // Read back everything the child wrote.
  ::lseek(output_fd_, 0, SEEK_SET);
  char buffer[4096];
  ssize_t count;
  while ((count = ::read(output_fd_, buffer, sizeof(buffer))) > 0 ||
         (count < 0 && errno == EINTR)) {
    if (count > 0) result.output.append(buffer, static_cast<std::size_t>(count));
  }
  ::close(output_fd_);
  output_fd_ = -1;
  while (!result.output.empty() && (result.output.back() == '\n' || result.output.back() == ' ')) {
    result.output.pop_back();
  }
  return result;
}

ProcessResult RunProcess(const std::vector<std::string>& argv, std::string_view stdin_text) {
  PipedProcess process(argv);
  process.Write(stdin_text.data(), stdin_text.size());
  return process.Finish();
}

}  // namespace marionette::internal
