// Files that appear whole or not at all: written under a hidden temporary name in the target's
// folder and renamed onto the target when complete (rename is atomic within one file system), so a
// run killed half-way leaves no file at the target name, only a `.NAME.partial-PID` beside it.
#pragma once

#include <filesystem>
#include <string>

namespace autopath {

class OutputFile {
 public:
  // Throws InputError (key `key`) if the target's folder does not exist or the target is a folder.
  OutputFile(std::filesystem::path target, const char* key);
  ~OutputFile();  // removes the temporary file unless Commit() succeeded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }
  // Renames the temporary file onto the target. Throws std::runtime_error if that fails.
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// `text` written whole to `target` through an OutputFile (the one way the project writes a file).
// Throws InputError (key `key`) when the folder is missing or a write fails, std::runtime_error when
// the rename fails; the temporary file never stays behind.
void WriteWholeFile(const std::filesystem::path& target, const std::string& text, const char* key);

}  // namespace autopath
