#include "tarmac/train/metrics_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tarmac/util/params.h"

namespace tarmac {
namespace {

// Keeps the lines of `path` accepted by `keep` (header lines always kept by the
// caller's rule).
template <typename Keep>
void filter_lines(const std::string& path, Keep keep) {
  std::ifstream in(path);
  if (!in) return;
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (keep(line)) lines.push_back(line);
  }
  in.close();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
  }
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

MetricsLog::MetricsLog(const std::string& dir, std::vector<std::string> columns,
                       bool resume, int64_t resume_update)
    : columns_(std::move(columns)) {
  const std::string csv_path = dir + "/metrics.csv";
  const std::string jsonl_path = dir + "/metrics.jsonl";
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i)
    header += (i ? "," : "") + columns_[i];
  if (resume) {
    filter_lines(csv_path, [&](const std::string& l) {
      if (l == header) return true;
      return !l.empty() &&
             std::strtoll(l.c_str(), nullptr, 10) <= resume_update;
    });
    filter_lines(jsonl_path, [&](const std::string& l) {
      const auto pos = l.find("\"update\":");
      return pos != std::string::npos &&
             std::strtoll(l.c_str() + pos + 9, nullptr, 10) <= resume_update;
    });
    std::ifstream check(csv_path);
    std::string first;
    std::getline(check, first);
    if (first != header) {
      throw InputError("cannot resume: " + csv_path +
                       " is missing or has other columns");
    }
    csv_.open(csv_path, std::ios::app);
    jsonl_.open(jsonl_path, std::ios::app);
  } else {
    csv_.open(csv_path, std::ios::trunc);
    jsonl_.open(jsonl_path, std::ios::trunc);
    csv_ << header << "\n";
    csv_.flush();
  }
  if (!csv_ || !jsonl_)
    throw InputError("cannot write metrics in '" + dir + "'");
}

void MetricsLog::write(const std::vector<double>& values) {
  std::ostringstream csv, json;
  json << "{";
  for (size_t i = 0; i < columns_.size(); ++i) {
    const std::string v = format_number(values[i]);
    csv << (i ? "," : "") << v;
    json << (i ? "," : "") << "\"" << columns_[i]
         << "\":" << (v == "nan" ? "null" : v);
  }
  json << "}";
  csv_ << csv.str() << "\n";
  jsonl_ << json.str() << "\n";
  csv_.flush();
  jsonl_.flush();
}

}  // namespace tarmac
