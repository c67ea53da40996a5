#include "offtrack/cli/commands.hpp"

#include <algorithm>
#include <utility>

namespace offtrack::cli {

namespace {
std::vector<std::pair<int, AddCommand>>& registry() {
  static std::vector<std::pair<int, AddCommand>> r;  // constructed on first use
  return r;
}
}  // namespace

Registration::Registration(int order, AddCommand add) {
  registry().emplace_back(order, add);
}

std::vector<Command> add_all(CLI::App& parent) {
  auto entries = registry();
  std::stable_sort(entries.begin(), entries.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Command> out;
  for (const auto& [order, add] : entries) out.push_back(add(parent));
  return out;
}

}  // namespace offtrack::cli
