// The one exception type for bad input: a file, an argument, a config value. It carries where the
// problem is (file, line, key path) so the command-line program can print one line and exit with 2.
// Nothing throws inside a control tick: algorithms return statuses instead.
#pragma once

#include <stdexcept>
#include <string>

namespace autopath {

class InputError : public std::runtime_error {
 public:
  // `line` is 1-based; 0 means "no line" (a missing file, a command-line argument).
  InputError(std::string file, int line, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace autopath
