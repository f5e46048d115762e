// RunProcess (bench/io/subprocess.h): the exit status, the captured output, a program that
// cannot start or is killed, each with one line naming the program.
#include "bench/io/subprocess.h"

#include <gtest/gtest.h>

#include <string>

namespace eodbench {
namespace {

TEST(RunProcess, CapturesTheOutputOfAProgramThatSucceeds) {
  const ProcessResult r = RunProcess({"printf", "%s,%s", "a b", "c"}, ChildOutput::kCapture);
  EXPECT_TRUE(r.started);
  EXPECT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "a b,c");
}

TEST(RunProcess, GivesTheChildNoInput) {
  const ProcessResult r = RunProcess({"/bin/cat"}, ChildOutput::kCapture);  // ends at once
  EXPECT_TRUE(r.ok()) << r.failure;
  EXPECT_EQ(r.output, "");
}

TEST(RunProcess, NamesTheProgramAndItsExitCode) {
  const ProcessResult r = RunProcess({"/bin/sh", "-c", "echo out; exit 3"}, ChildOutput::kCapture);
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.output, "out\n");
  EXPECT_EQ(r.failure, "/bin/sh: exited with code 3");
}

TEST(RunProcess, NamesAProgramThatCannotStart) {
  for (const ChildOutput output : {ChildOutput::kForward, ChildOutput::kCapture}) {
    const ProcessResult r = RunProcess({"/nonexistent/python3", "x.py"}, output);
    EXPECT_FALSE(r.started);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failure, "/nonexistent/python3: cannot run it: No such file or directory");
    const ProcessResult in_path = RunProcess({"eodbench-no-such-program"}, output);
    EXPECT_EQ(in_path.failure,
              "eodbench-no-such-program: cannot run it: No such file or directory");
  }
}

TEST(RunProcess, NamesTheSignalThatEndedIt) {
  const ProcessResult r = RunProcess({"/bin/sh", "-c", "kill -9 $$"});
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.signal, 9);
  EXPECT_EQ(r.failure, "/bin/sh: ended by signal 9 (Killed)");
}

TEST(RunProcessDeathTest, NeedsAProgram) {
  EXPECT_DEATH(RunProcess({}), "RunProcess needs the program to run");
}

}  // namespace
}  // namespace eodbench
