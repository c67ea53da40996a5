// The input-file policy. See input_file.hpp.
#include "offtrack/io/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <vector>

namespace offtrack::io {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Where a message about `path` points: the naming key's location, or the file itself.
Location at(const std::string& path, const Location& where) {
  return where.file.empty() ? Location{path, 0, 0} : where;
}

/// The message prefix naming the file when the location is the naming key's.
std::string named(const std::string& path, const Location& where) {
  return where.file.empty() || where.file == path ? "" : fmt::format("'{}': ", path);
}

[[noreturn]] void too_large(const std::string& path, std::uintmax_t max_bytes,
                            const Location& where) {
  throw InputError(at(path, where), "",
                   fmt::format("{}the file is larger than the limit of {} MiB", named(path, where),
                               max_bytes >> 20),
                   "is this the right file?");
}

/// Reads all of `fd` (at most `max_bytes`) into a string.
std::string read_all(int fd, const std::string& path, std::uintmax_t max_bytes,
                     const Location& where) {
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw InputError(
          at(path, where), "",
          fmt::format("{}cannot read file ({})", named(path, where), std::strerror(err)));
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) too_large(path, max_bytes, where);
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

/// Every file read so far, by device and inode (what a link finally names), with its name.
struct ReadFile {
  dev_t dev;
  ino_t ino;
  std::string path;
};
std::mutex g_read_mutex;
std::vector<ReadFile> g_read;

void note_read(const struct stat& st, const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_read_mutex);
  for (const ReadFile& r : g_read)
    if (r.dev == st.st_dev && r.ino == st.st_ino) return;
  g_read.push_back({st.st_dev, st.st_ino, path});
}

}  // namespace

std::string input_named_by(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return {};
  const std::lock_guard<std::mutex> lock(g_read_mutex);
  for (const ReadFile& r : g_read)
    if (r.dev == st.st_dev && r.ino == st.st_ino) return r.path;
  return {};
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes,
                            const Location& where) {
  if (path == "-") return read_all(STDIN_FILENO, "standard input", max_bytes, where);
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw InputError(
        at(path, where), "",
        fmt::format("{}cannot open file ({})", named(path, where), std::strerror(err)));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    throw InputError(
        at(path, where), "",
        fmt::format("{}cannot open file ({})", named(path, where), std::strerror(err)));
  }
  if (S_ISDIR(st.st_mode))
    throw InputError(
        at(path, where), "",
        fmt::format("{}cannot open file ({})", named(path, where), std::strerror(EISDIR)));
  if (!S_ISREG(st.st_mode))
    throw InputError(at(path, where), "",
                     fmt::format("{}cannot read {}: input must be a regular file",
                                 named(path, where), kind_of(st.st_mode)),
                     "give a file, or '-' to read standard input");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) too_large(path, max_bytes, where);
  note_read(st, path);
  // Back to blocking reads (a regular file never blocks, but be explicit).
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return read_all(fd, path, max_bytes, where);
}

}  // namespace offtrack::io
