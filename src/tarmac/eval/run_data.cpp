#include "tarmac/eval/run_data.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tarmac/train/config.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// Parses a whole field as a number ("nan" and "inf" included, as
// format_number writes them).
bool parse_number(const std::string& text, double* value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

void read_metrics(const std::string& path, RunData* run) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || split_csv_line(line).empty()) {
    throw InputError(path + ": empty file, expected a header row");
  }
  run->columns = split_csv_line(line);
  for (const auto& column : run->columns) {
    if (column.empty() ||
        !run->metrics.emplace(column, std::vector<double>()).second) {
      throw InputError(path + ": empty or repeated column name in the header");
    }
  }
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(line_number);
    if (fields.size() != run->columns.size()) {
      throw InputError(where + ": " + std::to_string(fields.size()) +
                       " fields, the header has " +
                       std::to_string(run->columns.size()));
    }
    for (size_t i = 0; i < fields.size(); ++i) {
      double value = 0;
      if (!parse_number(fields[i], &value)) {
        throw InputError(where + ": column '" + run->columns[i] +
                         "' is not a number: '" + fields[i] + "'");
      }
      run->metrics[run->columns[i]].push_back(value);
    }
  }
}

void flatten(const YAML::Node& node, const std::string& prefix,
             std::map<std::string, std::string>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (node.IsScalar()) {
    (*out)[prefix] = node.Scalar();
  } else if (!node.IsNull()) {
    YAML::Emitter emitter;
    emitter << YAML::Flow << node;
    (*out)[prefix] = emitter.c_str();
  }
}

void read_config(const std::string& path, RunData* run) {
  try {
    flatten(YAML::LoadFile(path), "", &run->config);
  } catch (const YAML::Exception& e) {
    throw InputError("cannot read '" + path + "': " + e.what());
  }
  // Keys added after the run was trained take their defaults, as when its
  // config is loaded for training: runs from before and after a new option
  // can then be grouped by it. A config that no longer loads keeps its own
  // keys only.
  try {
    std::map<std::string, std::string> resolved;
    flatten(YAML::Load(Config::load(path).to_yaml()), "", &resolved);
    run->config.insert(resolved.begin(), resolved.end());
  } catch (const std::exception&) {
  }
}

void read_final_eval(const std::string& path, RunData* run) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  const nlohmann::json j =
      nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) {
    throw InputError(path + ": not a JSON object (malformed or truncated)");
  }
  std::map<std::string, double> values;
  for (const auto& item : j.items()) {
    if (item.value().is_number())
      values[item.key()] = item.value().get<double>();
  }
  run->final_eval = values;
}

}  // namespace

const std::vector<double>& RunData::metric_column(
    const std::string& name) const {
  const auto it = metrics.find(name);
  if (it == metrics.end()) {
    throw InputError(dir + "/metrics.csv has no column '" + name +
                     "' (available: " + join(columns) + ")");
  }
  return it->second;
}

double RunData::last_metric(const std::string& name) const {
  const auto it = metrics.find(name);
  if (it == metrics.end() || it->second.empty()) return std::nan("");
  return it->second.back();
}

double RunData::training_time_s() const {
  const auto it = metrics.find("wall_time_s");
  if (it == metrics.end() || it->second.empty()) return std::nan("");
  const std::vector<double>& wall = it->second;
  double before_resumes = 0;
  for (size_t i = 1; i < wall.size(); ++i)
    if (wall[i] < wall[i - 1]) before_resumes += wall[i - 1];
  return before_resumes + wall.back();
}

const std::string& RunData::config_value(const std::string& key) const {
  if (config.empty()) {
    throw InputError(dir + " has no config.yaml, needed for the key '" + key +
                     "'");
  }
  const auto it = config.find(key);
  if (it == config.end()) {
    std::vector<std::string> keys;
    for (const auto& kv : config) keys.push_back(kv.first);
    throw InputError(dir + "/config.yaml has no key '" + key +
                     "' (available: " + join(keys) + ")");
  }
  return it->second;
}

RunData load_run(const std::string& dir) {
  if (!fs::is_directory(dir)) {
    throw InputError("run directory '" + dir + "' does not exist");
  }
  const std::string metrics_path = dir + "/metrics.csv";
  if (!fs::exists(metrics_path)) {
    throw InputError("'" + dir +
                     "' is not a run directory: it has no metrics.csv");
  }
  RunData run;
  run.dir = dir;
  read_metrics(metrics_path, &run);
  if (fs::exists(dir + "/config.yaml")) read_config(dir + "/config.yaml", &run);
  if (fs::exists(dir + "/final_eval.json")) {
    read_final_eval(dir + "/final_eval.json", &run);
  }
  return run;
}

std::string default_group_name(const std::string& dir) {
  fs::path path = fs::absolute(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // trailing slash
  const std::string name = path.filename().string();
  const bool seed_dir =
      name.size() > 5 && name.compare(0, 5, "seed_") == 0 &&
      name.find_first_not_of("0123456789", 5) == std::string::npos;
  return seed_dir ? path.parent_path().filename().string() : name;
}

}  // namespace tarmac
