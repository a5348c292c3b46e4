#pragma once
// The checks of options CLI11 converts itself, with messages that say what is wanted.
#include <CLI/CLI.hpp>

#include <string>

namespace fastnav::cli {

/// A number in [lo, hi]; NaN and text are refused: "'TEXT' is not WHAT". The text is read with
/// CLI11's own conversion, the one that then fills the option.
CLI::Validator number_in(double lo, double hi, const std::string& what);

}  // namespace fastnav::cli
