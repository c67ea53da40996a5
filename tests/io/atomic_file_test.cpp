// io.atomic: temp file + rename, nothing partial left, inputs never overwritten.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "offtrack/base/error.hpp"
#include "offtrack/io/atomic_file.hpp"

namespace fs = std::filesystem;
using offtrack::io::AtomicOutput;

namespace {

struct TempDir {
  fs::path dir;
  TempDir() {
    dir = fs::temp_directory_path() /
          ("offtrack-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("io.atomic_file.commit_renames_into_place") {
  TempDir t;
  const auto out = (t.dir / "out.csv").string();
  {
    AtomicOutput o(out, {});
    o.stream() << "hello\n";
    CHECK_FALSE(fs::exists(out));  // still in the temporary
    CHECK(t.entries() == 1);
    o.commit();
  }
  CHECK(slurp(out) == "hello\n");
  CHECK(t.entries() == 1);
}

TEST_CASE("io.atomic_file.no_commit_leaves_nothing") {
  TempDir t;
  const auto out = (t.dir / "out.csv").string();
  {
    std::ofstream(out) << "old\n";
    AtomicOutput o(out, {});
    o.stream() << "partial";
  }  // e.g. an exception unwound past it
  CHECK(slurp(out) == "old\n");
  CHECK(t.entries() == 1);
}

TEST_CASE("io.atomic_file.refuses_to_overwrite_an_input") {
  TempDir t;
  const auto in = (t.dir / "in.toml").string();
  std::ofstream(in) << "x = 1\n";
  const auto other = (t.dir / "." / "in.toml").string();
  CHECK_THROWS_WITH(AtomicOutput(other, {in}),
                    Catch::Contains("option '-o': refusing to overwrite input file"));
  fs::create_hard_link(in, t.dir / "link.toml");
  CHECK_THROWS_AS(AtomicOutput((t.dir / "link.toml").string(), {in}), offtrack::InputError);
  CHECK(slurp(in) == "x = 1\n");
}

TEST_CASE("io.atomic_file.missing_directory_is_an_input_error") {
  CHECK_THROWS_WITH(AtomicOutput("/nonexistent-dir/out.csv", {}),
                    Catch::Contains("cannot create '/nonexistent-dir/out.csv' (No such file"));
}
