#include "option_checks.hpp"

namespace fastnav::cli {

CLI::Validator number_in(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !(v >= lo && v <= hi)) return "'" + text + "' is not " + what;
        return {};
      },
      what);
}

}  // namespace fastnav::cli
