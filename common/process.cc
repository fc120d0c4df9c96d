#include "common/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <chrono>

extern char** environ;

namespace hexbench {

namespace {

// argv[0] as execve needs it: a path as given when it has a '/', else the first executable of
// that name on PATH; empty when there is none.
std::string findProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string folders = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= folders.size();) {
    const std::size_t end = std::min(folders.find(':', start), folders.size());
    const std::string folder = folders.substr(start, end - start);
    const std::string candidate = (folder.empty() ? "." : folder) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

}  // namespace

ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& working_directory, double timeout,
                         int timeout_signal, double grace, const std::vector<std::string>& environment) {
  ProgramResult result;
  if (argv.empty()) return result;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return result;
  // The program is found on PATH here, in the parent, so that the child only calls what is
  // safe between fork and exec in a process with threads.
  const std::string program = findProgram(argv[0]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The environment, built here for the same reason: this process's variables but those that
  // `environment` sets, then those.
  std::vector<std::string> variables;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string variable = *e;
    const std::string name = variable.substr(0, variable.find('=') + 1);
    const bool replaced = name.size() > 1 && std::any_of(environment.begin(), environment.end(),
                                                         [&](const std::string& v) { return v.compare(0, name.size(), name) == 0; });
    if (!replaced) variables.push_back(variable);
  }
  variables.insert(variables.end(), environment.begin(), environment.end());
  std::vector<char*> envp;
  for (std::string& v : variables) envp.push_back(v.data());
  envp.push_back(nullptr);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = getpid();
  const pid_t pid = program.empty() || null_fd < 0 ? -1 : fork();
  if (pid == 0) {
    // The program dies with this process, even when it is killed with SIGKILL (a gnuplot left
    // running would write into a result folder being removed). Only async-signal-safe calls
    // until exec.
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(127);
    if (dup2(null_fd, STDIN_FILENO) < 0 || dup2(pipe_fds[1], STDOUT_FILENO) < 0 || dup2(pipe_fds[1], STDERR_FILENO) < 0)
      _exit(127);
    if (!working_directory.empty() && chdir(working_directory.c_str()) != 0) _exit(127);
    // Signals this process ignores (SIGPIPE, SIGXFSZ) would stay ignored across exec.
    signal(SIGPIPE, SIG_DFL);
    signal(SIGXFSZ, SIG_DFL);
    execve(program.c_str(), args.data(), envp.data());
    _exit(127);
  }
  if (null_fd >= 0) close(null_fd);
  close(pipe_fds[1]);
  if (pid < 0) {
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
