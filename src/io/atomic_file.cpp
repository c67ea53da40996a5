#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "io/error.hpp"

namespace offtrack::io {

namespace fs = std::filesystem;

namespace {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec) && !ec) return true;
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

mode_t current_umask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
}

}  // namespace

AtomicOutput::AtomicOutput(std::string path, const std::vector<std::string>& inputs,
                           std::string option)
    : path_(std::move(path)), option_(std::move(option)) {
  if (is_stdout()) return;
  for (const auto& input : inputs) {
    if (same_file(path_, input))
      throw InputError({}, option_, fmt::format("refusing to overwrite input file '{}'", input),
                       "choose another output file");
  }
  std::error_code ec;
  if (fs::is_directory(path_, ec))
    throw InputError({}, option_, fmt::format("'{}' is a directory", path_));
  const fs::path target(path_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // fmt::format, not "." + name: GCC 12's -Wrestrict misfires on that concatenation.
  std::string templ = (dir / fmt::format(".{}.XXXXXX", target.filename().string())).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) {
    const int err = errno;
    throw InputError({}, option_,
                     fmt::format("cannot create '{}' ({})", path_, std::strerror(err)));
  }
  ::fchmod(fd, 0666 & ~current_umask());
  ::close(fd);
  temp_ = templ;
  file_ = std::make_unique<std::ofstream>(temp_, std::ios::binary | std::ios::trunc);
  if (!*file_) {
    discard();
    throw InputError({}, option_, fmt::format("cannot write '{}'", path_));
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) discard();
}

void AtomicOutput::discard() noexcept {
  file_.reset();
  if (!temp_.empty()) std::remove(temp_.c_str());
  temp_.clear();
}

std::ostream& AtomicOutput::stream() {
  if (is_stdout()) return std::cout;
  return *file_;
}

void AtomicOutput::commit() {
  if (is_stdout()) {
    std::cout.flush();
    if (!std::cout) throw InputError({}, option_, "cannot write to standard output");
    committed_ = true;
    return;
  }
  file_->flush();
  file_->close();
  if (!*file_) {
    discard();
    throw InputError({}, option_, fmt::format("cannot write '{}'", path_));
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw InputError({}, option_, fmt::format("cannot write '{}' ({})", path_, std::strerror(err)));
  }
  temp_.clear();
  file_.reset();
  committed_ = true;
}

}  // namespace offtrack::io
