// Output that is never left half-written and never overwrites an input.
//
// A path of "-" means standard output. Any other path is written to a temporary file in the same
// directory (".NAME.XXXXXX", mode 0666 & ~umask) and renamed over `path` by commit(); if commit()
// is never reached (an exception, an early return) the destructor removes the temporary, so the
// destination is either untouched or complete.
#pragma once

#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace offtrack::io {

class AtomicOutput {
 public:
  /// Throws InputError, naming `option` (e.g. "-o"), when `path` is the same file as any of
  /// `inputs` (same inode, or same canonical path), is a directory, or its temporary cannot be
  /// created (e.g. the directory does not exist).
  AtomicOutput(std::string path, const std::vector<std::string>& inputs, std::string option = "-o");
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  std::ostream& stream();
  /// Flushes and moves the output into place. Throws InputError on a write or rename failure
  /// (the temporary is removed first).
  void commit();

  bool is_stdout() const { return path_ == "-"; }
  const std::string& path() const { return path_; }

 private:
  void discard() noexcept;
  std::string path_, option_, temp_;
  std::unique_ptr<std::ofstream> file_;
  bool committed_ = false;
};

}  // namespace offtrack::io
