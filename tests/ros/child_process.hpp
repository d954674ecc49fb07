#pragma once

#include <csignal>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace anchorlab::ros::test {

/// A program run in a process group of its own (roscore starts rosmaster and rosout), its
/// output to `log`; stop() interrupts the whole group and waits for it.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setsid();
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      std::vector<char*> args;
      for (const std::string& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
      }
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void stop() {
    if (pid_ <= 0) {
      return;
    }
    ::kill(-pid_, SIGINT);
    for (int i = 0; i < 100; ++i) {  // up to 5 s, then for certain
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        // The group's other members (rosmaster, rosout) got the same SIGINT.
        ::kill(-pid_, SIGKILL);
        pid_ = 0;
        return;
      }
      ::usleep(50000);
    }
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      pid_ = 0;
    }
  }

 private:
  pid_t pid_ = 0;
};

}  // namespace anchorlab::ros::test
