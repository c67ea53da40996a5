// Benchmark (not a test): the peak memory of the command as a user runs it — the resident set
// high-water mark (getrusage ru_maxrss of the child, KiB) of `offtrack render TEMPLATE` (the
// sheet to PDF, its own paper and scale) and of `offtrack analyze TEMPLATE` for every AASHTO
// template, next to the process alone (`offtrack --version`: the binary and its shared libraries,
// ~12 MiB of it file pages), so the sheet's own share can be read off. Issue 24's target: the
// WB-67 sheet at most 25 MiB. Every figure is the median of kReps runs with its min and max, MiB.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

constexpr int kReps = 5;

struct Peak {
  double median = 0, min = 0, max = 0;  ///< MiB
};

/// The peak resident set of one run of the command with `args` (MiB); its output discarded.
double peak_mib(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(OFFTRACK_EXE));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, OFFTRACK_EXE, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error("memory_bench: cannot run " OFFTRACK_EXE);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("memory_bench: " + args.front() + " failed");
  return usage.ru_maxrss / 1024.0;
}

Peak peak(const std::vector<std::string>& args) {
  std::vector<double> m;
  for (int i = 0; i < kReps; ++i) m.push_back(peak_mib(args));
  std::sort(m.begin(), m.end());
  return {m[m.size() / 2], m.front(), m.back()};
}

std::string cell(const Peak& p) {
  return fmt::format("{:.1f} [{:.1f}-{:.1f}]", p.median, p.min, p.max);
}

int run() {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / fmt::format("offtrack-memory-{}", getpid());
  fs::create_directories(out);
  std::vector<fs::path> templates;
  for (const auto& e : fs::directory_iterator(fs::path(OFFTRACK_SOURCE_DIR) / "templates/aashto"))
    if (e.path().extension() == ".toml") templates.push_back(e.path());
  std::sort(templates.begin(), templates.end());

  const Peak base = peak({"--version"});
  fmt::print(
      "peak resident set, MiB (median [min-max] of {} runs); the process alone "
      "(offtrack --version): {}\n\n",
      kReps, cell(base));
  fmt::print("{:<17} {:>20} {:>20} {:>14}\n", "template", "render (PDF)", "analyze",
             "render - alone");
  double worst = 0;
  for (const fs::path& t : templates) {
    const Peak render = peak({"render", t.string(), "-o", (out / "sheet.pdf").string()});
    const Peak analyze = peak({"analyze", t.string()});
    worst = std::max(worst, render.median);
    fmt::print("{:<17} {:>20} {:>20} {:>14.1f}\n", t.stem().string(), cell(render), cell(analyze),
               render.median - base.median);
  }
  fmt::print("\nlargest sheet: {:.1f} MiB\n", worst);
  fs::remove_all(out);
  return 0;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
}
