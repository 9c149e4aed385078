#pragma once
// Running the tools as child processes from the tests.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../temp_dir.hpp"

namespace stride::tools_test {

inline std::string binDir() {
    return std::string(STRIDE_BINARY_DIR) + "/bin";
}
inline std::string bin(const std::string& name) {
    return binDir() + "/" + name;
}

inline std::string readFile(const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

struct Result {
    int exit_code = -1;  // -signal when killed
    std::string out, err;
};

// Runs a shell command line; stdout and stderr captured separately.
inline Result run(const std::string& cmd) {
    const std::string err_file =
        (std::filesystem::temp_directory_path() / ("stride_test_err_" + std::to_string(getpid())))
            .string();
    Result r;
    FILE* p = popen((cmd + " 2>" + err_file).c_str(), "r");
    if (p == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int st = pclose(p);
    r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
    r.err = readFile(err_file);
    std::filesystem::remove(err_file);
    return r;
}

// A background child (its own process group) with stdout+stderr to a file.
class Child {
  public:
    Child(const std::vector<std::string>& argv, const std::string& out_file) {
        pid_ = fork();
        if (pid_ == 0) {
            setpgid(0, 0);
            FILE* f = freopen(out_file.c_str(), "w", stdout);
            (void)f;
            dup2(1, 2);
            std::vector<char*> a;
            for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
            a.push_back(nullptr);
            execv(a[0], a.data());
            _exit(127);
        }
    }
    ~Child() {
        if (pid_ > 0 && !reaped_) {
            kill(-pid_, SIGKILL);
            wait(5.0);
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    pid_t pid() const { return pid_; }
    void signal(int sig) const { kill(pid_, sig); }
    // Waits up to timeout_s; returns the exit code (-signal), or -1000 on timeout.
    int wait(double timeout_s) {
        if (reaped_) return code_;
        const auto end = std::chrono::steady_clock::now() +
                         std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
        while (std::chrono::steady_clock::now() < end) {
            int st = 0;
            const pid_t r = waitpid(pid_, &st, WNOHANG);
            if (r == pid_) {
                reaped_ = true;
                code_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
                return code_;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return -1000;
    }
    bool alive() {
        if (reaped_) return false;
        int st = 0;
        const pid_t r = waitpid(pid_, &st, WNOHANG);
        if (r == pid_) {
            reaped_ = true;
            code_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
            return false;
        }
        return true;
    }

  private:
    pid_t pid_ = -1;
    bool reaped_ = false;
    int code_ = 0;
};

// Polls pred every 20 ms for up to timeout_s.
template <typename Pred>
bool waitFor(Pred&& pred, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>(timeout_s * 1000));
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return pred();
}

using test_util::TempDir;  // tests/unit/temp_dir.hpp

}  // namespace stride::tools_test
