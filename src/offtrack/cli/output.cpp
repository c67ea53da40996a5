#include "offtrack/cli/output.hpp"

#include "offtrack/io/atomic_file.hpp"

namespace offtrack::cli {

void write_output(const std::string& path, std::string_view bytes,
                  const std::vector<std::string>& inputs, const std::string& option) {
  io::AtomicOutput out(path, inputs, option);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

}  // namespace offtrack::cli
