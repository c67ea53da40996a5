#include "render/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "io/error.hpp"

namespace offtrack::render::detail {

namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int err) {
  throw io::InputError({path, 0, 0}, "",
                       fmt::format("cannot write output: {}: {}", what, std::strerror(err)));
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  std::string name = path + ".XXXXXX.tmp";
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = ::mkstemps(buf.data(), 4);
  if (fd < 0) fail(path, "creating a temporary file", errno);
  const std::string tmp(buf.data());
  const auto cleanup = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, what, err);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      cleanup("writing");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) cleanup("setting permissions");
  if (::fsync(fd) != 0) cleanup("flushing");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "closing", err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "renaming the temporary file", err);
  }
}

}  // namespace offtrack::render::detail
