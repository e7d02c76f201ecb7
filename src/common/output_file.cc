#include "common/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "common/input_error.h"

namespace autopath {

OutputFile::OutputFile(std::filesystem::path target, const char* key) : target_(std::move(target)) {
  if (target_.filename().empty()) {
    throw InputError(target_.string(), 0, key, "names a folder, not a file");
  }
  std::filesystem::path folder = target_.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw InputError(target_.string(), 0, key, "folder '" + folder.string() + "' does not exist");
  }
  if (std::filesystem::is_directory(target_, ec)) {
    throw InputError(target_.string(), 0, key, "is a folder");
  }
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+ at -O3.
  std::string name = ".";
  name.append(target_.filename().string()).append(".partial-").append(std::to_string(::getpid()));
  temporary_ = folder / name;
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);  // may not exist yet: nothing to report
  }
}

void OutputFile::Commit() {
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + target_.string() + ": " +
                             std::strerror(errno));
  }
  committed_ = true;
}

void WriteWholeFile(const std::filesystem::path& target, const std::string& text, const char* key) {
  OutputFile file(target, key);
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target.string(), 0, key, "cannot write the file");
    out << text;
    out.flush();
    if (!out) throw InputError(target.string(), 0, key, "writing the file failed");
  }
  file.Commit();
}

}  // namespace autopath
