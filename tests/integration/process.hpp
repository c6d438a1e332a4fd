// Real processes for the integration tests: started with posix_spawn, output to files, waited
// for with a timeout (polling the exit, never a fixed sleep) and killed by pid when the test ends.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace windloads::test_support {

// Where the executables and the shipped configs are (compile definitions of the test target).
inline const std::string kBin = WINDLOADS_BIN_DIR;
inline const std::string kConfig = WINDLOADS_CONFIG_DIR;

inline bool eventually(const std::function<bool()>& condition, double timeout_seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
    while (std::chrono::steady_clock::now() < deadline) {
        if (condition()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return condition();
}

inline std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class Process {
public:
    // Runs argv[0] with the arguments; stdout and stderr go to log_path.  new_group puts it in a
    // process group of its own (so a test can check that it left nothing behind).
    Process(std::vector<std::string> argv, const std::string& log_path, bool new_group = false) : log_(log_path) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawnattr_t attr;
        posix_spawnattr_init(&attr);
        sigset_t none;
        sigemptyset(&none);
        posix_spawnattr_setsigmask(&attr, &none);
        short flags = POSIX_SPAWN_SETSIGMASK;
        if (new_group) {
            flags |= POSIX_SPAWN_SETPGROUP;
            posix_spawnattr_setpgroup(&attr, 0);
        }
        posix_spawnattr_setflags(&attr, flags);
        std::vector<char*> args;
        for (auto& a : argv) args.push_back(a.data());
        args.push_back(nullptr);
        const int rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
        if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
    }
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;
    ~Process() {
        if (!status_) {
            ::kill(pid_, SIGKILL);
            int st = 0;
            waitpid(pid_, &st, 0);
        }
    }

    pid_t pid() const { return pid_; }
    void signal(int sig) const {
        if (!status_) ::kill(pid_, sig);
    }
    // The wait status once it has exited within the timeout, else nothing.
    std::optional<int> wait(double timeout_seconds) {
        eventually([this] { return poll(); }, timeout_seconds);
        return status_;
    }
    bool running() { return !poll(); }
    std::string log() const { return read_text(log_); }

    static bool exited_with(const std::optional<int>& status, int code) {
        return status && WIFEXITED(*status) && WEXITSTATUS(*status) == code;
    }

private:
    bool poll() {
        if (status_) return true;
        int st = 0;
        if (waitpid(pid_, &st, WNOHANG) == pid_) status_ = st;
        return status_.has_value();
    }
    pid_t pid_ = -1;
    std::string log_;
    std::optional<int> status_;
};

}  // namespace windloads::test_support
