#include "common/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

extern char** environ;

namespace hexbench {

ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& working_directory, double timeout,
                         int timeout_signal, double grace) {
  ProgramResult result;
  if (argv.empty()) return result;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return result;
  posix_spawn_file_actions_t actions;
  bool prepared = posix_spawn_file_actions_init(&actions) == 0;
  prepared = prepared && posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) == 0 &&
             posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO) == 0 &&
             posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO) == 0 &&
             (working_directory.empty() ||
              posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str()) == 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  // A program that cannot be found or started is reported by posix_spawnp itself (glibc).
  const int spawned = prepared ? posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) : -1;
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    return result;
  }
  result.started = true;
  // Read until the program closes its output. When the time is up it gets the timeout signal
  // and, unless that was SIGKILL, the grace period to finish before SIGKILL.
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      if (result.timed_out || timeout_signal == SIGKILL) {
        kill(pid, SIGKILL);
        result.timed_out = true;
        break;
      }
      kill(pid, timeout_signal);
      result.timed_out = true;
      deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace);
      continue;
    }
    pollfd fd{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&fd, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline check above ends it
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  close(pipe_fds[0]);
  int status = 0;
  pid_t waited = 0;
  do {
    waited = waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (waited != pid) return result;  // no status to report: exit_code stays −1
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.end_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return result;
}

}  // namespace hexbench
