#pragma once
// A temporary directory (mkdtemp below the system's temporary directory), removed with all it
// holds on destruction.
#include <filesystem>
#include <string>

namespace scree::test {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "scree-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace scree::test
