// Subcommands of the `tarmac` command-line tool; each registers itself on the
// CLI11 app.
#ifndef TARMAC_CLI_COMMANDS_H_
#define TARMAC_CLI_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace tarmac::cli {

// `tarmac info`: versions, threads and the active BLAS.
void add_info_command(CLI::App& app);
// `tarmac train --config FILE [key=value ...] --out DIR [--resume]`.
void add_train_command(CLI::App& app);
// `tarmac eval --checkpoint FILE --episodes N --seed S [--json]`.
void add_eval_command(CLI::App& app);

// `tarmac bench [--json] [--quick]`.
void add_bench_command(CLI::App& app);

// `tarmac sweep --spec FILE`.
void add_sweep_command(CLI::App& app);

// `tarmac launch --nproc N -- train ...`.
void add_launch_command(CLI::App& app);

// `tarmac report RUN_DIRS... --out DIR`: aggregate runs over seeds.
void add_report_command(CLI::App& app);
// `tarmac replay --checkpoint F --episodes N --seed S --out DIR`.
void add_replay_command(CLI::App& app);
// `tarmac render REPLAY --out F.gif [--frames DIR]`.
void add_render_command(CLI::App& app);
// `tarmac analyze REPLAY_DIR --figure NAME --out DIR`: paper Figure 4.
void add_analyze_command(CLI::App& app);

// `tarmac shapes-image --seed S --size 50 --out F.png`: one SHAPES image.
void add_shapes_image_command(CLI::App& app);
// `tarmac house-view --seed S --out F.png`: one house and the agents' views.
void add_house_view_command(CLI::App& app);
// `tarmac pp-plan [--start CELLS] [--beam N] [--exact NODES]`: the planned
// joint search of easy Predator-Prey.
void add_pp_plan_command(CLI::App& app);

}  // namespace tarmac::cli

#endif  // TARMAC_CLI_COMMANDS_H_
