// io.output_policy: what AtomicOutput does with each kind of target (issue 11): FIFOs and
// character devices written straight through, symlinks replaced through the link, the mode kept,
// hard links refused, the temporary created only when writing starts.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "offtrack/base/error.hpp"
#include "offtrack/io/atomic_file.hpp"

namespace fs = std::filesystem;
using offtrack::io::AtomicOutput;

namespace {

struct Dir {
  fs::path dir;
  Dir() {
    static int n = 0;
    dir = fs::temp_directory_path() /
          ("offtrack-policy-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::create_directories(dir);
  }
  ~Dir() { fs::remove_all(dir); }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
};

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

mode_t mode_of(const std::string& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

}  // namespace

TEST_CASE("io.output_policy.temporary_only_when_writing_starts") {
  Dir d;
  AtomicOutput o(d / "out.csv", {});
  CHECK(d.entries() == 0);  // nothing yet: the work comes first
  o.stream() << "x\n";
  CHECK(d.entries() == 1);
  o.commit();
  CHECK(read_all(d / "out.csv") == "x\n");
  CHECK(d.entries() == 1);
}

TEST_CASE("io.output_policy.empty_output_is_still_written") {
  Dir d;
  AtomicOutput o(d / "out.csv", {});
  o.commit();
  CHECK(fs::is_regular_file(d / "out.csv"));
  CHECK(fs::file_size(d / "out.csv") == 0);
}

TEST_CASE("io.output_policy.keeps_the_mode_of_an_existing_file") {
  Dir d;
  const std::string out = d / "secret.csv";
  std::ofstream(out) << "old\n";
  ::chmod(out.c_str(), 0600);
  AtomicOutput o(out, {});
  o.write("new\n");
  o.commit();
  CHECK(read_all(out) == "new\n");
  CHECK(mode_of(out) == 0600);
}

TEST_CASE("io.output_policy.refuses_a_file_with_hard_links") {
  Dir d;
  const std::string out = d / "a.csv";
  std::ofstream(out) << "old\n";
  fs::create_hard_link(out, d / "b.csv");
  CHECK_THROWS_WITH(AtomicOutput(out, {}), Catch::Contains("has 2 hard links"));
  CHECK(read_all(d / "b.csv") == "old\n");
}

TEST_CASE("io.output_policy.replaces_the_target_of_a_symlink") {
  Dir d;
  fs::create_directories(d.dir / "real");
  const std::string target = d / "real/out.csv";
  std::ofstream(target) << "old\n";
  ::chmod(target.c_str(), 0640);
  fs::create_symlink("real/out.csv", d / "link.csv");
  {
    AtomicOutput o(d / "link.csv", {});
    o.write("new\n");
    o.commit();
  }
  CHECK(fs::is_symlink(d / "link.csv"));  // the link stays a link
  CHECK(read_all(target) == "new\n");
  CHECK(mode_of(target) == 0640);
  CHECK(d.entries() == 2);                                                // real/ and link.csv
  CHECK(std::distance(fs::directory_iterator(d.dir / "real"), {}) == 1);  // no temporary
}

TEST_CASE("io.output_policy.dangling_symlink_creates_its_target") {
  Dir d;
  fs::create_symlink("new.csv", d / "link.csv");
  AtomicOutput o(d / "link.csv", {});
  o.write("x\n");
  o.commit();
  CHECK(fs::is_symlink(d / "link.csv"));
  CHECK(read_all(d / "new.csv") == "x\n");
}

TEST_CASE("io.output_policy.fifo_is_written_straight_through") {
  Dir d;
  const std::string fifo = d / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string got;
  std::thread reader([&] { got = read_all(fifo); });
  {
    AtomicOutput o(fifo, {});
    CHECK(o.is_direct());
    o.write("through the pipe\n");
    o.commit();
  }
  reader.join();
  CHECK(got == "through the pipe\n");
  struct stat st {};
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));  // still a FIFO
  CHECK(d.entries() == 1);
}

TEST_CASE("io.output_policy.character_devices_are_written_straight_through") {
  {
    AtomicOutput o("/dev/null", {});
    CHECK(o.is_direct());
    o.write("discarded\n");
    o.commit();
  }
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  // A full disk is reported with the system's reason.
  AtomicOutput full("/dev/full", {});
  full.write(std::string(100000, 'x'));
  CHECK_THROWS_WITH(full.commit(), Catch::Contains("No space left on device"));
}

TEST_CASE("io.output_policy.directories_are_refused") {
  Dir d;
  CHECK_THROWS_WITH(AtomicOutput(d.dir.string(), {}), Catch::Contains("is a directory"));
}
