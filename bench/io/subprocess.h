#ifndef EODBENCH_BENCH_IO_SUBPROCESS_H_
#define EODBENCH_BENCH_IO_SUBPROCESS_H_

#include <string>
#include <vector>

namespace eodbench {

// What happens to a child's standard output: it goes where eodbench's goes, or into
// ProcessResult::output.
enum class ChildOutput { kForward, kCapture };

// How a child process ended.
struct ProcessResult {
  bool started = false;  // whether the program could be run at all
  int exit_code = -1;    // its exit code, if it exited
  int signal = 0;        // the signal that ended it, if one did
  std::string output;    // its standard output, with ChildOutput::kCapture
  // Empty if it exited with code 0; else one line naming the program and what went wrong:
  //   "python3: cannot run it: No such file or directory"
  //   "python3: exited with code 1"
  //   "python3: ended by signal 9 (Killed)"
  std::string failure;

  bool ok() const { return failure.empty(); }
};

// Runs the program argv[0] (looked up in PATH when it has no '/') with the arguments
// argv[1], ..., and waits for it to end. Its standard input is /dev/null, its standard error
// eodbench's, its standard output as `output` says, its environment eodbench's. It is killed
// when eodbench dies (PR_SET_PDEATHSIG), so that a killed eodbench leaves no child writing
// into folders a resumed command has since cleaned. A program that cannot start or fails is
// not an exception: see ProcessResult::failure. `argv` is non-empty (EODBENCH_DEMAND).
// The one place where bench/ starts a process that ends before it returns; only the CLI calls it.
ProcessResult RunProcess(const std::vector<std::string>& argv,
                         ChildOutput output = ChildOutput::kForward);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_SUBPROCESS_H_
