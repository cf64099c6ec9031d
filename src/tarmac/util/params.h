// Named, typed parameters with defaults and validation, used by environment
// registries and the training config (open_spiel style: every game declares a
// parameter table).
#ifndef TARMAC_UTIL_PARAMS_H_
#define TARMAC_UTIL_PARAMS_H_

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tarmac {

// Error raised for any invalid user input (unknown key, bad value, missing
// file, corrupt data). The message always names the offending key or file.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Kind of value a parameter holds.
enum class ParamType { kInt, kDouble, kBool, kString };

// Declaration of one parameter: its name, type, default (as text), help and
// constraints.
struct ParamDef {
  std::string name;
  ParamType type;
  std::string default_value;
  std::string help;
  double min = -1e300;  // inclusive bounds for numbers
  double max = 1e300;
  std::vector<std::string> choices;  // allowed values for strings (empty: any)
};

// A set of parameter values checked against a table of ParamDefs. Values are
// stored as text and parsed on access; every setter validates immediately and
// throws InputError naming the key.
class Params {
 public:
  Params() = default;
  // Creates the parameter set of `defs`, each at its default; `scope` prefixes
  // error messages.
  Params(std::vector<ParamDef> defs, std::string scope);

  // Sets `key` to `value` (text form); throws InputError for an unknown key or
  // a bad value.
  void set(const std::string& key, const std::string& value);
  // True if `key` is declared.
  bool has(const std::string& key) const;

  int get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  bool get_bool(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;

  // Declared parameters in declaration order, and the current text value of
  // each.
  const std::vector<ParamDef>& defs() const { return defs_; }
  const std::string& raw(const std::string& key) const;
  // Table of names, defaults and help, for `--help` style listings.
  std::string describe() const;

 private:
  const ParamDef& def(const std::string& key) const;
  std::vector<ParamDef> defs_;
  std::map<std::string, std::string> values_;
  std::string scope_;
};

}  // namespace tarmac

#endif  // TARMAC_UTIL_PARAMS_H_
