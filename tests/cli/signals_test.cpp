// cli.signals: a render and a trace killed midway with SIGINT, SIGTERM or SIGHUP (issue 11), or
// SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM or SIGPIPE (issue 25), leave the target as the old file or the
// new complete one, and nothing else. The kill lands at several moments (before, during and after
// writing); whatever the moment, the invariant must hold. A file-size limit (SIGXFSZ, `ulimit -f`)
// is a write error: exit 2 naming it, the target as it was.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "run.hpp"

using offtrack::test::run;
using offtrack::test::slurp;
using offtrack::test::source_file;
using offtrack::test::TempDir;

namespace {

/// Starts OFFTRACK_BINARY with `args` (stdout and stderr to /dev/null), kills it with `sig` after
/// `delay`, and returns the wait status.
int run_and_kill(const std::vector<std::string>& args, int sig, std::chrono::milliseconds delay) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    std::string binary = OFFTRACK_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(127);
    if (std::freopen("/dev/null", "w", stderr) == nullptr) ::_exit(127);
    const struct rlimit no_core { 0, 0 };  // SIGQUIT's default action dumps core
    ::setrlimit(RLIMIT_CORE, &no_core);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

/// For each signal and delay: the target (holding "old") ends as "old" or as `complete`, the
/// directory holds only `inputs` + 1 entries, and a killed process died of that signal.
void check_kills(const TempDir& tmp, const std::vector<std::string>& args,
                 const std::string& target, const std::string& complete, std::size_t inputs) {
  int killed = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE}) {
    const bool first = sig == SIGINT || sig == SIGTERM || sig == SIGHUP;
    for (int ms : {30, 150, 400, 800}) {
      if (!first && (ms == 30 || ms == 800)) continue;  // the middle of the run for the rest
      { std::ofstream(target, std::ios::binary) << "old"; }
      const int status = run_and_kill(args, sig, std::chrono::milliseconds(ms));
      INFO("signal " << sig << " after " << ms << " ms, status " << status);
      if (WIFSIGNALED(status)) {
        CHECK(WTERMSIG(status) == sig);  // the handler re-raises: the status tells the truth
        ++killed;
      } else {
        CHECK(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 0);
      }
      const std::string now = slurp(target);
      CHECK((now == "old" || now == complete));
      CHECK(tmp.entries() == inputs + 1);  // no temporary left behind
    }
  }
  CHECK(killed > 0);  // at least some kills landed while it ran
}

}  // namespace

TEST_CASE("cli.signals.killed_trace_leaves_old_or_complete_output") {
  TempDir tmp;
  // A long trace: 100 laps of a square with 90-degree corners (26 000 ft), every 0.5 ft.
  std::string path = "units = 'ft'\nstart = { x = 0, y = 0, heading_deg = 0 }\n";
  for (int i = 0; i < 100; ++i)
    path +=
        "[[segment]]\nstraight = 200\n[[segment]]\narc = { radius = 60, angle_deg = 90, turn = "
        "'left' }\n";
  const auto p = tmp.write("p.toml", path);
  const auto v = tmp.write("v.toml", slurp(source_file("templates/vehicles/sayers-table1.toml")));
  const auto out = tmp.path("out.csv");
  const std::vector<std::string> args{"trace",  "--vehicle", v,    "--path", p,
                                      "--step", "0.5",       "-o", out};
  REQUIRE(run(tmp, args).code == 0);
  const std::string complete = slurp(out);
  REQUIRE(complete.size() > 1000000);
  check_kills(tmp, args, out, complete, 2);
}

TEST_CASE("cli.signals.killed_render_leaves_old_or_complete_output") {
  TempDir tmp;
  const auto out = tmp.path("sheet.png");
  const std::vector<std::string> args{
      "render", source_file("templates/aashto/wb-67.toml"), "-o", out, "--dpi", "300"};
  REQUIRE(run(tmp, args).code == 0);
  const std::string complete = slurp(out);
  REQUIRE(complete.size() > 1000);
  check_kills(tmp, args, out, complete, 0);
}

TEST_CASE("cli.signals.file_size_limit_is_a_write_error") {
  TempDir tmp;
  std::string path = "units = 'ft'\nstart = { x = 0, y = 0, heading_deg = 0 }\n";
  for (int i = 0; i < 20; ++i)
    path +=
        "[[segment]]\nstraight = 200\n[[segment]]\narc = { radius = 60, angle_deg = 90, turn = "
        "'left' }\n";
  const auto p = tmp.write("p.toml", path);
  const auto v = tmp.write("v.toml", slurp(source_file("templates/vehicles/sayers-table1.toml")));
  const auto out = tmp.path("out.csv");
  { std::ofstream(out, std::ios::binary) << "old"; }
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::string binary = OFFTRACK_BINARY;
    std::vector<std::string> args{binary, "trace",  "--vehicle", v,    "--path",
                                  p,      "--step", "0.5",       "-o", out};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(127);
    if (std::freopen(tmp.path("err.txt").c_str(), "w", stderr) == nullptr) ::_exit(127);
    const struct rlimit small { 65536, 65536 };  // 64 KiB: the CSV is ~1 MB
    ::setrlimit(RLIMIT_FSIZE, &small);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  INFO("status " << status << ", stderr: " << slurp(tmp.path("err.txt")));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(slurp(tmp.path("err.txt")).find("File too large") != std::string::npos);
  CHECK(slurp(out) == "old");
  CHECK(tmp.entries() == 4);  // p.toml, v.toml, out.csv, err.txt: no temporary
}
