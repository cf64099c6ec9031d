#include "cli/validators.h"

#include <cstdint>
#include <string>

namespace tarmac::cli {
namespace {

CLI::Validator int_at_least(int64_t least, const std::string& what,
                            const std::string& name) {
  return CLI::Validator(
      [least, what](std::string& input) -> std::string {
        int64_t value = 0;
        if (!CLI::detail::lexical_cast(input, value))
          return "must be " + what + ", got '" + input + "'";
        if (value < least) return "must be " + what + ", got " + input;
        return std::string();
      },
      name);
}

}  // namespace

CLI::Validator positive_int() {
  return int_at_least(1, "a positive integer", "POSITIVE");
}

CLI::Validator non_negative_int() {
  return int_at_least(0, "a non-negative integer", "NONNEGATIVE");
}

}  // namespace tarmac::cli
