#include "tarmac/eval/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "tarmac/util/file_io.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

using nlohmann::ordered_json;
using Json = nlohmann::json;

// Four decimals keep the files small; +0.0 turns -0 into 0 so that rounding
// tiny negative values does not print "-0.0".
double round4(double x) { return std::round(x * 1e4) / 1e4 + 0.0; }

ordered_json rounded(const std::vector<double>& values) {
  ordered_json out = ordered_json::array();
  for (double v : values) out.push_back(round4(v));
  return out;
}

ordered_json header_json(const ReplayHeader& h) {
  ordered_json j;
  j["schema"] = kReplaySchemaName;
  j["version"] = kReplaySchemaVersion;
  j["env"] = {{"name", h.env_name}, {"params", h.env_params}};
  j["map"] = {{"rows", h.rows}, {"cols", h.cols}};
  j["max_agents"] = h.max_agents;
  j["max_steps"] = h.max_steps;
  j["actions"] = h.action_names;
  j["scene"] = h.scene;
  j["model"] = {{"comm", h.comm}, {"rounds", h.rounds}};
  if (h.round_timing != "next_step")
    j["model"]["round_timing"] = h.round_timing;
  j["checkpoint"] = h.checkpoint;
  j["seed"] = h.seed;
  j["episode"] = h.episode;
  j["greedy"] = h.greedy;
  return j;
}

ordered_json agent_json(const ReplayAgent& a) {
  ordered_json j;
  j["alive"] = a.alive;
  if (a.spawned) j["new"] = true;
  j["pos"] = {a.row, a.col};
  if (!a.alive) return j;
  j["action"] = a.action;
  j["probs"] = rounded(a.probs);
  j["gate"] = a.gate ? ordered_json(round4(*a.gate)) : ordered_json(nullptr);
  if (a.gate_open) j["gate_open"] = *a.gate_open;
  j["reward"] = round4(a.reward);
  if (!a.observation.is_null()) j["obs"] = a.observation;
  if (!a.goal.empty()) j["goal"] = a.goal;
  return j;
}

ordered_json step_json(const ReplayStep& s) {
  ordered_json j;
  j["t"] = s.t;
  j["n_active"] = s.n_active;
  j["reward"] = round4(s.reward);
  if (s.collisions) j["collisions"] = *s.collisions;
  ordered_json agents = ordered_json::array();
  for (const ReplayAgent& a : s.agents) agents.push_back(agent_json(a));
  j["agents"] = std::move(agents);
  j["attention_ids"] = s.attention_ids;
  ordered_json rounds = ordered_json::array();
  for (const auto& matrix : s.attention) {
    ordered_json rows = ordered_json::array();
    for (const auto& row : matrix) rows.push_back(rounded(row));
    rounds.push_back(std::move(rows));
  }
  j["attention"] = std::move(rounds);
  return j;
}

ordered_json footer_json(const ReplayFooter& f) {
  ordered_json j;
  j["footer"] = true;
  j["steps"] = f.steps;
  j["success"] = f.success ? ordered_json(*f.success) : ordered_json(nullptr);
  j["total_reward"] = round4(f.total_reward);
  ordered_json metrics = ordered_json::object();
  for (const auto& kv : f.metrics) metrics[kv.first] = round4(kv.second);
  j["metrics"] = std::move(metrics);
  ordered_json positions = ordered_json::array();
  for (const auto& p : f.final_positions)
    positions.push_back({p.first, p.second});
  j["final_positions"] = std::move(positions);
  return j;
}

// Raised inside the parser; the caller adds the file and line.
struct SchemaError {
  std::string message;
};

void require(bool ok, const std::string& message) {
  if (!ok) throw SchemaError{message};
}

std::pair<int, int> position(const Json& j) {
  require(j.is_array() && j.size() == 2, "a position must be [row, col]");
  return {j[0].get<int>(), j[1].get<int>()};
}

ReplayHeader parse_header(const Json& j) {
  require(j.value("schema", "") == kReplaySchemaName,
          std::string("the first line must be the header (\"schema\": \"") +
              kReplaySchemaName + "\")");
  const int version = j.at("version").get<int>();
  require(version == kReplaySchemaVersion,
          "schema version " + std::to_string(version) + " is not supported (" +
              std::to_string(kReplaySchemaVersion) + " is)");
  ReplayHeader h;
  h.env_name = j.at("env").at("name").get<std::string>();
  h.env_params =
      j.at("env").at("params").get<std::map<std::string, std::string>>();
  h.rows = j.at("map").at("rows").get<int>();
  h.cols = j.at("map").at("cols").get<int>();
  h.max_agents = j.at("max_agents").get<int>();
  h.max_steps = j.at("max_steps").get<int>();
  h.action_names = j.at("actions").get<std::vector<std::string>>();
  h.scene = j.at("scene");
  h.comm = j.at("model").at("comm").get<std::string>();
  h.rounds = j.at("model").at("rounds").get<int>();
  h.round_timing =
      j.at("model").value("round_timing", std::string("next_step"));
  h.checkpoint = j.at("checkpoint").get<std::string>();
  h.seed = j.at("seed").get<uint64_t>();
  h.episode = j.at("episode").get<int>();
  h.greedy = j.at("greedy").get<bool>();
  require(h.rows > 0 && h.cols > 0 && h.max_agents > 0,
          "map size and max_agents must be positive");
  return h;
}

ReplayAgent parse_agent(const Json& j, int num_actions) {
  ReplayAgent a;
  a.alive = j.at("alive").get<bool>();
  a.spawned = j.value("new", false);
  std::tie(a.row, a.col) = position(j.at("pos"));
  if (!a.alive) return a;
  a.action = j.at("action").get<int>();
  a.probs = j.at("probs").get<std::vector<double>>();
  require(a.action >= 0 && a.action < num_actions, "action out of range");
  require(static_cast<int>(a.probs.size()) == num_actions,
          "probs must have one entry per action");
  const Json& gate = j.at("gate");
  if (!gate.is_null()) a.gate = gate.get<double>();
  if (j.contains("gate_open")) a.gate_open = j.at("gate_open").get<bool>();
  a.reward = j.at("reward").get<double>();
  if (j.contains("obs")) a.observation = j.at("obs");
  a.goal = j.value("goal", "");
  return a;
}

ReplayStep parse_step(const Json& j, const ReplayHeader& h, int expected_t) {
  ReplayStep s;
  s.t = j.at("t").get<int>();
  require(s.t == expected_t, "expected step t = " + std::to_string(expected_t));
  s.n_active = j.at("n_active").get<int>();
  s.reward = j.at("reward").get<double>();
  if (j.contains("collisions")) s.collisions = j.at("collisions").get<int>();
  const Json& agents = j.at("agents");
  require(agents.is_array() && static_cast<int>(agents.size()) == h.max_agents,
          "agents must list all " + std::to_string(h.max_agents) + " slots");
  for (const Json& a : agents) {
    s.agents.push_back(parse_agent(a, static_cast<int>(h.action_names.size())));
  }
  s.attention_ids = j.at("attention_ids").get<std::vector<int>>();
  for (int id : s.attention_ids) {
    require(id >= 0 && id < h.max_agents && s.agents[id].alive,
            "attention_ids must name alive agents");
  }
  s.attention =
      j.at("attention").get<std::vector<std::vector<std::vector<double>>>>();
  require(static_cast<int>(s.attention.size()) == h.rounds,
          "attention must hold one matrix per round (" +
              std::to_string(h.rounds) + ")");
  const size_t n = s.attention_ids.size();
  for (const auto& matrix : s.attention) {
    require(matrix.size() == n, "an attention matrix needs one row per id");
    for (const auto& row : matrix) {
      require(row.size() == n, "an attention row needs one weight per id");
    }
  }
  return s;
}

ReplayFooter parse_footer(const Json& j) {
  ReplayFooter f;
  f.steps = j.at("steps").get<int>();
  const Json& success = j.at("success");
  if (!success.is_null()) f.success = success.get<bool>();
  f.total_reward = j.at("total_reward").get<double>();
  f.metrics = j.at("metrics").get<std::map<std::string, double>>();
  for (const Json& p : j.at("final_positions")) {
    f.final_positions.push_back(position(p));
  }
  return f;
}

}  // namespace

int replay_action_index(const ReplayHeader& header, const std::string& name) {
  const auto& names = header.action_names;
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string replay_to_jsonl(const Replay& replay) {
  std::string out = header_json(replay.header).dump() + "\n";
  for (const ReplayStep& s : replay.steps) out += step_json(s).dump() + "\n";
  return out + footer_json(replay.footer).dump() + "\n";
}

Replay replay_from_jsonl(const std::string& text, const std::string& origin) {
  Replay replay;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_footer = false;
  try {
    while (std::getline(in, line)) {
      ++line_no;
      require(!have_footer, "nothing may follow the footer line");
      require(!line.empty(), "empty line");
      const Json j = Json::parse(line);
      require(j.is_object(), "each line must be a JSON object");
      if (line_no == 1) {
        replay.header = parse_header(j);
      } else if (j.value("footer", false)) {
        replay.footer = parse_footer(j);
        require(replay.footer.steps == static_cast<int>(replay.steps.size()),
                "footer steps does not match the number of step lines");
        have_footer = true;
      } else {
        replay.steps.push_back(parse_step(
            j, replay.header, static_cast<int>(replay.steps.size())));
      }
    }
    ++line_no;  // errors found after the last line point past it
    require(line_no > 1, "empty file");
    require(have_footer, "no footer line (truncated file?)");
  } catch (const SchemaError& e) {
    throw InputError(origin + ":" + std::to_string(line_no) + ": " + e.message);
  } catch (const Json::exception& e) {
    throw InputError(origin + ":" + std::to_string(line_no) +
                     ": malformed replay line: " + e.what());
  }
  return replay;
}

void write_replay_file(const std::string& path, const Replay& replay) {
  write_text_file(path, replay_to_jsonl(replay));
}

Replay read_replay_file(const std::string& path) {
  return replay_from_jsonl(read_text_file(path, "replay file"), path);
}

std::string replay_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "episode_%04d.jsonl", index);
  return name;
}

std::vector<std::string> list_replay_files(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("replay directory '" + dir + "' does not exist");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("episode_", 0) == 0 && entry.path().extension() == ".jsonl")
      files.push_back(entry.path().string());
  }
  if (files.empty()) {
    throw InputError("replay directory '" + dir +
                     "' holds no episode_*.jsonl files");
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace tarmac
