// Caption text for the plot's word wrap: the wrap (render/plot.cpp) breaks lines at every ASCII
// space, and a `$...$` math run broken across two lines loses its pairing (each line is parsed on
// its own, render/math_text.hpp). keep_math_together() turns the spaces inside each math run into
// U+2009 THIN SPACE, which the wrap does not break at and which is the spacing a journal sets
// around relations anyway ("$Δ = |ρ_λ|$" stays on one line).
#pragma once

#include <string>

namespace offtrack::compose {

inline std::string keep_math_together(const std::string& text) {
  std::string out;
  bool in_math = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size()) {  // an escape (\$, \\, \mathrm): copied as is
      out += c;
      out += text[++i];
      continue;
    }
    if (c == '$') in_math = !in_math;
    if (c == ' ' && in_math)
      out += "\u2009";
    else
      out += c;
  }
  return out;
}

}  // namespace offtrack::compose
