#pragma once
// A scratch folder for unit tests that write files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace stride::test_util {

// A fresh folder under /tmp, removed at the end of the test unless it failed (kept to debug).
class TempDir {
  public:
    explicit TempDir(const std::string& name)
        : path_((std::filesystem::temp_directory_path() /
                 ("stride_" + name + "_" + std::to_string(getpid())))
                    .string()) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        if (!::testing::Test::HasFailure()) {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    operator const std::string&() const { return path_; }
    const std::string& str() const { return path_; }

  private:
    std::string path_;
};

}  // namespace stride::test_util
