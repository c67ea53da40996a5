#include "offtrack/cli/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "offtrack/base/error.hpp"

namespace offtrack::cli {

namespace {

namespace fs = std::filesystem;

std::string find_data_dir() {
  if (const char* env = std::getenv("OFFTRACK_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    const fs::path installed = bin.parent_path() / "share" / "offtrack";
    if (fs::is_directory(installed / "styles", ec)) return installed.string();
    std::ifstream marker(bin / "offtrack-data-dir");
    std::string line;
    if (marker && std::getline(marker, line) && !line.empty()) return line;
  }
  throw InputError({}, "OFFTRACK_DATA_DIR",
                   "cannot find the data directory (styles/, templates/) of offtrack",
                   "set OFFTRACK_DATA_DIR to the directory that holds styles/ and templates/");
}

}  // namespace

const std::string& data_dir() {
  static const std::string dir = find_data_dir();
  return dir;
}

std::string data_path(const std::string& relative) {
  return data_dir() + "/" + relative;
}

}  // namespace offtrack::cli
