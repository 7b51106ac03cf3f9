#pragma once
// Child processes for the command-line tools the report adapter drives (gnuplot, ffmpeg):
// no shell, arguments passed as they are, stdin fed through a pipe, stdout and stderr collected
// in an anonymous temporary file so that a chatty child can never block.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace marionette::internal {

// Full path of executable `name` on $PATH, or an empty path when there is none.
std::filesystem::path FindExecutable(std::string_view name);

struct ProcessResult {
  int exit_code = -1;  // the child's exit status, or 128 + signal number when it was killed
  std::string output;  // what it wrote to stdout and stderr
};

class PipedProcess {
 public:
  // Starts argv[0] (searched on $PATH) with argv. Throws std::runtime_error naming the program
  // when it is not on $PATH or cannot be started.
  explicit PipedProcess(const std::vector<std::string>& argv);
  // Finishes the child if Finish() was not called (and discards its result).
  ~PipedProcess();
  PipedProcess(const PipedProcess&) = delete;
  PipedProcess& operator=(const PipedProcess&) = delete;

  // Writes all of `data` to the child's stdin. Returns false (without raising SIGPIPE) when
  // the child has closed its stdin, e.g. because it exited on an error.
  bool Write(const void* data, std::size_t size);
  // Closes the child's stdin, waits for it to exit and returns its status and output.
  ProcessResult Finish();
  bool finished() const { return pid_ < 0; }

 private:
  int pid_ = -1;
  int stdin_fd_ = -1;
  int output_fd_ = -1;
};

// Runs argv to completion with `stdin_text` as its input.
ProcessResult RunProcess(const std::vector<std::string>& argv, std::string_view stdin_text);

}  // namespace marionette::internal
