#include "core/format.h"

#include <cstdio>

namespace tumbledock {

std::string FormatNumbers(const char* format, double a, double b, double c) {
  const int n = std::snprintf(nullptr, 0, format, a, b, c);
  if (n <= 0) return "";
  std::string text(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, a, b, c);
  text.resize(static_cast<std::size_t>(n));
  return text;
}

}  // namespace tumbledock
