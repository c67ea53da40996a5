// Helpers for tests that check output with real readers (poppler, librsvg).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "offtrack/compose/style_file.hpp"
#include "offtrack/io/atomic_file.hpp"
#include "offtrack/io/source_date.hpp"
#include "offtrack/render/render.hpp"
#include "offtrack/render/style.hpp"

namespace offtrack::render::test {

/// The repository's styles/ folder, and a shipped style by name.
inline const std::string styles_dir = OFFTRACK_SOURCE_DIR "/styles";
inline Style style_named(const std::string& name) {
  return compose::read_style(compose::find_style(name, styles_dir));
}

/// Renders to `path` as the command line does: render_to_memory(), the date from
/// SOURCE_DATE_EPOCH, the bytes written atomically (io::AtomicOutput).
inline void render_file(const Scene& scene, const Style& style, const PageSetup& page,
                        const Placement& placement, Format format, const std::string& path,
                        RenderOptions options = {}) {
  options.date_epoch = io::source_date_epoch();
  const std::string bytes = render_to_memory(scene, style, page, placement, format, options);
  io::AtomicOutput out(path, {});
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

struct Run {
  int exit_code = -1;
  std::string out;  ///< stdout
};

/// Runs `command` through /bin/sh, capturing stdout (stderr passes through).
inline Run run(const std::string& command) {
  Run r;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline bool have_tool(const std::string& name) {
  return run("command -v " + name + " >/dev/null 2>&1").exit_code == 0;
}

/// A fresh directory for one test, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("offtrack-render-" + tag + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace offtrack::render::test
