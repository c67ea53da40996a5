// A structure-aware mutator for the plan targets (plan_fuzz, geojson_fuzz): besides libFuzzer's
// byte mutations it makes the edits that found the defects of issue 25, which random bytes reach
// only by luck:
//  - numbers: a number in the text becomes nan, inf, 1e400, -1e20, 4e12, 1e11, a count like
//    999999999, a subnormal, ...;
//  - nesting: a value is wrapped in up to 200 arrays, objects or GeometryCollections;
//  - counts: a DXF count group (90, 72-74, 76, 91, 93) gets a large value;
//  - repetition: a DXF entity or a JSON array element is repeated up to 64 times;
//  - long lines: a DXF line becomes 1000-1100 characters long.
// Byte 0 is the target's mode byte and is left alone (except by libFuzzer's own mutations).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace offtrack::fuzz {

namespace mutate {

inline const char* const kNumbers[] = {"nan",        "-nan",        "inf",
                                       "-inf",       "1e400",       "-1e400",
                                       "1e308",      "-1e20",       "1e20",
                                       "4e12",       "1e11",        "1e10",
                                       "0",          "-0",          "1e-320",
                                       "5e-324",     "-1",          "999999999",
                                       "2147483648", "1e-300",      "1e300",
                                       "0.5",        "1,5",         "",
                                       "3e9",        "-2147483649", "18446744073709551616",
                                       "1e9"};

inline bool number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

/// Replaces one numeric token of `s` (chosen at random) with an interesting value.
inline void replace_number(std::string& s, std::mt19937& rng) {
  if (s.empty()) return;
  std::size_t at = rng() % s.size();
  while (at < s.size() && !(s[at] >= '0' && s[at] <= '9')) ++at;
  if (at >= s.size()) return;
  std::size_t b = at, e = at;
  while (b > 0 && number_char(s[b - 1])) --b;
  while (e < s.size() && number_char(s[e])) ++e;
  s.replace(b, e - b, kNumbers[rng() % (sizeof kNumbers / sizeof *kNumbers)]);
}

/// Wraps the value starting at a random '[' or '{' (to the end of the text) in k levels.
inline void nest(std::string& s, std::mt19937& rng) {
  const std::size_t at = s.find_first_of("[{", rng() % (s.size() + 1));
  if (at == std::string::npos) return;
  const int k = 1 + static_cast<int>(rng() % 200);
  static const char* const kOpen[] = {
      "[", "{\"a\": ", "{\"type\": \"GeometryCollection\", \"geometries\": ["};
  static const char* const kClose[] = {"]", "}", "]}"};
  const int kind = static_cast<int>(rng() % 3);
  std::string open, close;
  for (int i = 0; i < k; ++i) {
    open += kOpen[kind];
    close += kClose[kind];
  }
  // Close where the wrapped value ends: after its matching bracket (outside strings), or at the
  // end.
  int depth = 0;
  bool str = false;
  std::size_t end = s.size();
  for (std::size_t i = at; i < s.size(); ++i) {
    const char c = s[i];
    if (str) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        str = false;
      continue;
    }
    if (c == '"')
      str = true;
    else if (c == '[' || c == '{')
      ++depth;
    else if ((c == ']' || c == '}') && --depth == 0) {
      end = i + 1;
      break;
    }
  }
  s.insert(end, close);
  s.insert(at, open);
}

/// Sets the value after a DXF count group to a large number.
inline void count(std::string& s, std::mt19937& rng) {
  static const char* const kCodes[] = {"\n90\n", "\n72\n", "\n73\n", "\n74\n",
                                       "\n76\n", "\n91\n", "\n93\n"};
  const std::string code = kCodes[rng() % 7];
  std::size_t at = s.find(code, rng() % (s.size() + 1));
  if (at == std::string::npos) at = s.find(code);
  if (at == std::string::npos) return;
  const std::size_t v = at + code.size(), e = s.find('\n', v);
  static const char* const kCounts[] = {"999999999", "2147483647", "65536", "100000", "-1"};
  s.replace(v, (e == std::string::npos ? s.size() : e) - v, kCounts[rng() % 5]);
}

/// Repeats a DXF entity (group 0 to the next group 0) or the text between two commas.
inline void repeat(std::string& s, std::mt19937& rng, std::size_t max_size) {
  const std::size_t from = rng() % (s.size() + 1);
  std::size_t b = s.find("\n0\n", from), e = std::string::npos;
  if (b != std::string::npos) e = s.find("\n0\n", b + 3);
  if (e == std::string::npos) {
    b = s.find(',', from);
    if (b == std::string::npos) return;
    e = s.find(',', b + 1);
    if (e == std::string::npos) return;
  }
  const std::string piece = s.substr(b, e - b);
  const int n = 1 + static_cast<int>(rng() % 64);
  std::string copies;
  for (int i = 0; i < n && s.size() + copies.size() + piece.size() <= max_size; ++i)
    copies += piece;
  s.insert(e, copies);
}

/// Makes a random line 1000-1100 characters long.
inline void long_line(std::string& s, std::mt19937& rng) {
  std::size_t at = s.find('\n', rng() % (s.size() + 1));
  if (at == std::string::npos) at = s.size();
  s.insert(at, std::string(1000 + rng() % 101, static_cast<char>('0' + rng() % 10)));
}

}  // namespace mutate

/// The body of LLVMFuzzerCustomMutator for the plan targets.
inline std::size_t mutate_plan(std::uint8_t* data, std::size_t size, std::size_t max_size,
                               unsigned seed) {
  std::mt19937 rng(seed);
  const unsigned choice = rng() % 8;
  if (choice < 3 || size < 2) return LLVMFuzzerMutate(data, size, max_size);
  std::string s(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (choice) {
    case 3:
      mutate::replace_number(s, rng);
      break;
    case 4:
      mutate::nest(s, rng);
      break;
    case 5:
      mutate::count(s, rng);
      break;
    case 6:
      mutate::repeat(s, rng, max_size);
      break;
    default:
      mutate::long_line(s, rng);
      break;
  }
  if (s.size() + 1 > max_size) s.resize(max_size - 1);
  std::memcpy(data + 1, s.data(), s.size());
  return s.size() + 1;
}

}  // namespace offtrack::fuzz
