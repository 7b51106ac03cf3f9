#pragma once
// Runs the real `marionette` binary for the CLI tests: exit status, stdout and stderr.

#include <unistd.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace marionette::testing {

struct CliOutput {
  int status = -1;
  std::string out;
  std::string err;
};

// `args` are appended to the binary's path (shell syntax). stderr goes through a file named
// after this process, so tests running in parallel do not share it.
inline CliOutput RunCli(const std::string& args) {
  const auto err_path =
      std::filesystem::temp_directory_path() / ("marionette_cli_stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string(MARIONETTE_BINARY) + " " + args + " 2>" + err_path.string();
  CliOutput o;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) o.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_path);
  o.err.assign(std::istreambuf_iterator<char>(in), {});
  return o;
}

// Writes `text` to a file of that name in the temporary directory and returns its path.
inline std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace marionette::testing
