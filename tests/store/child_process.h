#pragma once
// Ending a forked child in the store's SIGKILL tests.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace partsynth::store_testing {

/// SIGKILL the child `pid` and reap it. False (after a test failure) when it cannot be reaped or
/// had already failed on its own (an exit status other than 0).
inline bool kill_and_reap(pid_t pid) {
  kill(pid, SIGKILL);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "waitpid failed";
    return false;
  }
  if (!(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0))) {
    ADD_FAILURE() << "child failed with status " << status;
    return false;
  }
  return true;
}

}  // namespace partsynth::store_testing
