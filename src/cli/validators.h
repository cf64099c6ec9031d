// Validators for the CLI's numeric options, with messages a user can act on
// (CLI11's PositiveNumber reports "not in range 0.000000 to 1.8e308" for 0).
#ifndef TARMAC_CLI_VALIDATORS_H_
#define TARMAC_CLI_VALIDATORS_H_

#include <CLI/CLI.hpp>

namespace tarmac::cli {

// Accepts an integer of at least 1 ("POSITIVE" in --help).
CLI::Validator positive_int();

// Accepts an integer of at least 0 ("NONNEGATIVE" in --help).
CLI::Validator non_negative_int();

}  // namespace tarmac::cli

#endif  // TARMAC_CLI_VALIDATORS_H_
