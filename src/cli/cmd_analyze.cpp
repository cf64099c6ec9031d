// `tarmac analyze REPLAY_DIR --figure NAME --out DIR`: the paper's
// interpretation figures (Figure 4, Traffic Junction; Figure 2, SHAPES) and
// the attention by place relative to the prey (Predator-Prey) from a
// directory of replays, as PNG plus JSON.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "tarmac/eval/interpret.h"
#include "tarmac/eval/interpret_output.h"
#include "tarmac/eval/interpret_pp.h"
#include "tarmac/eval/interpret_strip.h"
#include "tarmac/eval/replay.h"
#include "tarmac/util/file_io.h"
#include "tarmac/util/params.h"

namespace tarmac::cli {

void add_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "analyze",
      "Interpretation figures from replays: brake_heatmap (paper Fig. 4a), "
      "attention_heatmap (4b), active_vs_attended (4c), all (Traffic "
      "Junction); shapes_strip (Fig. 2, SHAPES); pp_attention (whom "
      "predators attend to, Predator-Prey)");
  auto dir = std::make_shared<std::string>();
  auto figure = std::make_shared<std::string>("all");
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<InterpretOptions>();
  cmd->add_option("replay_dir", *dir,
                  "directory of episode_XXXX.jsonl (from `tarmac replay`)")
      ->required();
  cmd->add_option("--figure", *figure,
                  "brake_heatmap | attention_heatmap | active_vs_attended | "
                  "all | shapes_strip | pp_attention")
      ->capture_default_str();
  cmd->add_option("--out", *out, "directory for NAME.png and NAME.json")
      ->required();
  cmd->add_option("--round", options->round,
                  "communication round analysed, from 0 (-1: the last)")
      ->check(CLI::Range(-1, 64))
      ->capture_default_str();
  cmd->add_option("--threshold", options->threshold,
                  "attention weight above which an agent counts as attended")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--max-shift", options->max_shift,
                  "largest time shift of the rank correlation")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  auto strip = std::make_shared<StripOptions>();
  auto strip_agents = std::make_shared<int>(4);
  cmd->add_option("--strip-frames", strip->frames,
                  "shapes_strip: panels, at evenly spaced steps")
      ->check(CLI::Range(1, 30))
      ->capture_default_str();
  cmd->add_option("--strip-agents", *strip_agents,
                  "shapes_strip: draw the first (successful if any) episode "
                  "with this many agents")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->callback([=] {
    if (*figure == kShapesStripFigure) {
      std::vector<Replay> replays;
      std::vector<std::string> paths = list_replay_files(*dir);
      for (const std::string& path : paths) {
        replays.push_back(read_replay_file(path));
      }
      const int k = pick_strip_episode(replays, *strip_agents);
      strip->round = options->round;
      strip->threshold = options->threshold;
      const std::string base = figure_base_path(*out, kShapesStripFigure);
      nlohmann::json numbers = shapes_strip_json(replays[k], *strip);
      numbers["replay"] = paths[k];
      render_shapes_strip(replays[k], *strip).write_png(base + ".png");
      write_text_file(base + ".json", numbers.dump(1) + "\n");
      std::fprintf(stderr, "[analyze] wrote %s.png and %s.json\n", base.c_str(),
                   base.c_str());
      std::printf("shapes_strip episode %d (%s) steps",
                  replays[k].header.episode, paths[k].c_str());
      for (const auto& panel : numbers["panels"]) {
        std::printf(" %d", panel["t"].get<int>());
      }
      std::printf("\n");
      return;
    }
    if (*figure == kPpAttentionFigure) {
      PpAttention data(options->round);
      for (const std::string& path : list_replay_files(*dir)) {
        data.add(read_replay_file(path), path);
      }
      const std::string base = figure_base_path(*out, kPpAttentionFigure);
      data.render().write_png(base + ".png");
      write_text_file(base + ".json", data.to_json().dump(1) + "\n");
      std::fprintf(stderr, "[analyze] wrote %s.png and %s.json\n", base.c_str(),
                   base.c_str());
      std::printf("episodes %d  round %d  mean weight per sender\n",
                  data.episodes(), data.round());
      for (int r = 0; r < kPreyRelations; ++r) {
        std::printf("  receiver %-8s", prey_relation_name(r));
        for (int g : kSenderGroupOrder) {
          const double m = data.mean(r, g);
          if (std::isfinite(m)) {
            std::printf("  %s %.3f", sender_group_name(g), m);
          } else {
            std::printf("  %s n/a", sender_group_name(g));
          }
        }
        std::printf("\n");
      }
      return;
    }
    check_interpretation_figure(*figure);
    Interpretation data(*options);
    for (const std::string& path : list_replay_files(*dir)) {
      data.add(read_replay_file(path), path);
    }
    for (const std::string& path : write_interpretation(data, *figure, *out)) {
      std::fprintf(stderr, "[analyze] wrote %s\n", path.c_str());
    }
    if (data.round() >= 0) {
      std::printf("episodes %d  spearman", data.episodes());
      for (int k = 0; k <= options->max_shift; ++k) {
        const double rho = data.shifted_spearman(k);
        if (std::isfinite(rho)) {
          std::printf("  shift%d %.3f", k, rho);
        } else {
          std::printf("  shift%d n/a", k);
        }
      }
      std::printf("\n");
    }
  });
}

}  // namespace tarmac::cli
