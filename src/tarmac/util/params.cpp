#include "tarmac/util/params.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace tarmac {
namespace {

std::string type_name(ParamType t) {
  switch (t) {
    case ParamType::kInt:
      return "integer";
    case ParamType::kDouble:
      return "number";
    case ParamType::kBool:
      return "boolean";
    case ParamType::kString:
      return "string";
  }
  return "?";
}

bool parse_bool(const std::string& s, bool* out) {
  if (s == "true" || s == "1" || s == "yes" || s == "on") {
    *out = true;
    return true;
  }
  if (s == "false" || s == "0" || s == "no" || s == "off") {
    *out = false;
    return true;
  }
  return false;
}

bool parse_number(const std::string& s, bool integer, double* out) {
  if (s.empty()) return false;
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  if (integer) {
    long long v = std::strtoll(begin, &end, 10);
    *out = static_cast<double>(v);
  } else {
    *out = std::strtod(begin, &end);
  }
  return errno == 0 && end != begin && *end == '\0';
}

}  // namespace

Params::Params(std::vector<ParamDef> defs, std::string scope)
    : defs_(std::move(defs)), scope_(std::move(scope)) {
  for (const auto& d : defs_) values_[d.name] = d.default_value;
}

bool Params::has(const std::string& key) const {
  return values_.count(key) > 0;
}

const ParamDef& Params::def(const std::string& key) const {
  for (const auto& d : defs_) {
    if (d.name == key) return d;
  }
  std::ostringstream known;
  for (const auto& d : defs_) known << " " << d.name;
  throw InputError("unknown " + scope_ + " key '" + key +
                   "' (known:" + known.str() + ")");
}

void Params::set(const std::string& key, const std::string& value) {
  const ParamDef& d = def(key);
  auto fail = [&](const std::string& why) {
    throw InputError("bad value '" + value + "' for " + scope_ + " key '" +
                     key + "': " + why);
  };
  switch (d.type) {
    case ParamType::kInt:
    case ParamType::kDouble: {
      double v;
      if (!parse_number(value, d.type == ParamType::kInt, &v))
        fail("expected " + type_name(d.type));
      if (!(v >= d.min && v <= d.max)) {  // also rejects NaN
        std::ostringstream os;
        os << "must be in [" << d.min << ", " << d.max << "]";
        fail(os.str());
      }
      break;
    }
    case ParamType::kBool: {
      bool b;
      if (!parse_bool(value, &b)) fail("expected true or false");
      break;
    }
    case ParamType::kString:
      if (!d.choices.empty()) {
        bool ok = false;
        std::string list;
        for (const auto& c : d.choices) {
          ok = ok || c == value;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!ok) fail("expected one of: " + list);
      }
      break;
  }
  values_[key] = value;
}

const std::string& Params::raw(const std::string& key) const {
  def(key);
  return values_.at(key);
}

int Params::get_int(const std::string& key) const {
  return static_cast<int>(std::strtoll(raw(key).c_str(), nullptr, 10));
}

double Params::get_double(const std::string& key) const {
  return std::strtod(raw(key).c_str(), nullptr);
}

bool Params::get_bool(const std::string& key) const {
  bool b = false;
  parse_bool(raw(key), &b);
  return b;
}

const std::string& Params::get_string(const std::string& key) const {
  return raw(key);
}

std::string Params::describe() const {
  std::ostringstream os;
  for (const auto& d : defs_) {
    os << "  " << d.name << " (" << type_name(d.type) << ", default "
       << d.default_value << "): " << d.help << "\n";
  }
  return os.str();
}

}  // namespace tarmac
