#pragma once
/// printf-style text of up to three numbers, for readable messages (diagnoses, weight notes).
#include <string>

namespace tumbledock {

/// `format` (a literal with up to three %g/%f/%e conversions) filled with a, b, c; any length.
std::string FormatNumbers(const char* format, double a, double b = 0.0, double c = 0.0);

}  // namespace tumbledock
