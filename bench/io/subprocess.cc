#include "bench/io/subprocess.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "bench/io/demand.h"

namespace eodbench {
namespace {

// Closes a descriptor once, when it is still open.
void CloseFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Reads `fd` to its end into `out` (nothing if `out` is null).
void ReadAll(int fd, std::string* out) {
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    if (out != nullptr) out->append(buffer, static_cast<size_t>(n));
  }
}

}  // namespace

ProcessResult RunProcess(const std::vector<std::string>& argv, ChildOutput output) {
  EODBENCH_DEMAND(!argv.empty(), "RunProcess needs the program to run");
  ProcessResult result;
  const std::string& program = argv[0];
  // Everything the child needs, made before fork: after it, in a threaded process, the child
  // may only call async-signal-safe functions.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // exec_error: the child writes exec's errno into it; closed unread (O_CLOEXEC) when exec works.
  int exec_error[2] = {-1, -1};
  int out_pipe[2] = {-1, -1};
  if (::pipe2(exec_error, O_CLOEXEC) != 0 ||
      (output == ChildOutput::kCapture && ::pipe2(out_pipe, O_CLOEXEC) != 0)) {
    result.failure = program + ": cannot run it: " + std::strerror(errno);
    for (int* fd : {&exec_error[0], &exec_error[1], &out_pipe[0], &out_pipe[1]}) CloseFd(*fd);
    return result;
  }
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) std::_Exit(1);  // eodbench died before prctl
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    if (out_pipe[1] >= 0) ::dup2(out_pipe[1], STDOUT_FILENO);
    ::execvp(args[0], args.data());
    const int error = errno;
    [[maybe_unused]] const ssize_t written = ::write(exec_error[1], &error, sizeof error);
    std::_Exit(127);
  }
  const int fork_error = errno;
  CloseFd(exec_error[1]);
  CloseFd(out_pipe[1]);
  if (child < 0) {
    result.failure = program + ": cannot run it: " + std::strerror(fork_error);
    CloseFd(exec_error[0]);
    CloseFd(out_pipe[0]);
    return result;
  }
  int error = 0;
  ssize_t got = 0;
  do {
    got = ::read(exec_error[0], &error, sizeof error);
  } while (got < 0 && errno == EINTR);
  CloseFd(exec_error[0]);
  result.started = got != static_cast<ssize_t>(sizeof error);
  if (out_pipe[0] >= 0) ReadAll(out_pipe[0], result.started ? &result.output : nullptr);
  CloseFd(out_pipe[0]);
  int status = 0;
  pid_t waited = 0;
  do {
    waited = ::waitpid(child, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (!result.started) {
    result.failure = program + ": cannot run it: " + std::strerror(error);
  } else if (waited < 0) {
    result.failure = program + ": cannot wait for it: " + std::strerror(errno);
  } else if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    if (result.exit_code != 0) {
      result.failure = program + ": exited with code " + std::to_string(result.exit_code);
    }
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
    result.failure = program + ": ended by signal " + std::to_string(result.signal) + " (" +
                     strsignal(result.signal) + ")";
  }
  return result;
}

}  // namespace eodbench
