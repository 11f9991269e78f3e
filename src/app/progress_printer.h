#pragma once
/// The one place progress (engine/progress.h) reaches the console: stderr, prefixed with the
/// study's name. Notes are printed as lines. Counts are a bar redrawn in place on a terminal (at
/// most every 0.25 s, so it does not flicker) and a line on a log at most every 10 s or 5 % of
/// the total; the last count is always shown. With rate and time left when the total is known.
#include <string>

#include "engine/progress.h"

namespace tumbledock::app {

/// An observer that prints for `label`; empty (nothing printed) when `quiet`.
engine::ProgressObserver ProgressPrinter(const std::string& label, bool quiet);

}  // namespace tumbledock::app
