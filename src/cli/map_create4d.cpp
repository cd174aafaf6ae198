// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map create --type 4d: the 4-D map of an arm whose first joint turns about z.

#include "map_create4d.hpp"

#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map4d.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"

#include "format.hpp"
#include "map_commands.hpp"
#include "option_checks.hpp"
#include "progress.hpp"
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

namespace reuleaux::cli {

void add_map4d_options(CLI::App& app, Map4dArgs& args) {
  app.add_option("--type", args.type,
                 "6d: voxels with sampled poses on spheres (the original layout); 4d: cells of "
                 "height, tool-axis tilt and canonical planar position, for arms whose first "
                 "joint turns about z")
      ->check(CLI::IsMember({"6d", "4d"}));
  app.add_option("--tilt-step", args.tilt_step_deg, "4d: tool-axis tilt per cell (deg)")
      ->check(CLI::Range(0.1, 180.0));
  app.add_option("--roll-step", args.roll_step_deg,
                 "4d: roll about the tool axis per cell, when the last joint does not turn "
                 "fully (deg)")
      ->check(CLI::Range(1.0, 360.0));
  app.add_option("--configurations", args.configurations,
                 "4d: random configurations to draw (0: --per-cell times the cells)")
      ->check(count_in(0, 100'000'000'000));
  app.add_option("--per-cell", args.per_cell, "4d: configurations per cell when not given")
      ->check(CLI::Range(0.01, 1e4));
  app.add_option("--seed", args.seed, "4d: random seed");
  app.add_option("--refine", args.refine,
                 "4d: decide the cells on the edge of the reachable set by IK at their centres "
                 "(auto: with closed-form solvers)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("--split-edges", args.split_edges,
                 "4d, with --refine: split the cells left on that edge in two along each axis "
                 "and decide each sub-cell by IK at its centre and by the draws that entered it; "
                 "on: then split the sub-cells the edge passes through once more; auto: on with "
                 "a solver that returns every solution (ur, opw), else off; once: do not; "
                 "probe: as on, with the finer sub-cells whose centre IK cannot reach decided by "
                 "IK at 16 (32) points inside them instead of by the draws (more accurate at "
                 "the edge, slower)")
      ->check(CLI::IsMember({"auto", "on", "once", "off", "probe"}));
}

int create_map4d(const MapBuildArgs& build, const Map4dArgs& args, const std::string& output,
                 bool resolution_given) {
  pipeline::ArmOptions arm_opts = arm_options(build.solver);
  const auto arm = pipeline::make_arm(robot_request(build.robot), arm_opts);
  print_arm_notes(*arm);
  const Map4dSymmetry symmetry = pipeline::arm_map4d_symmetry(*arm);
  print_notes(pipeline::map4d_notes(*arm, symmetry));
  Map4dBuildOptions options;
  options.position_step_m = resolution_given ? build.resolution_m : options.position_step_m;
  options.tilt_step_rad = args.tilt_step_deg * std::numbers::pi / 180.0;
  options.roll_step_rad = args.roll_step_deg * std::numbers::pi / 180.0;
  options.configurations = args.configurations;
  options.configurations_per_cell = args.per_cell;
  options.seed = args.seed;
  std::string split = args.split_edges;
  if (split == "auto") {
    split = arm->solver().exhaustive() ? "on" : "off";
    if (!arm->solver().exhaustive() && arm->solver().closed_form() && args.refine != "off") {
      print_notes({"4-D map: the edge cells are decided by IK " +
                   std::string(arm->solver().name()) +
                   " at their centres but not split: it samples a free joint, and 16-32 solves "
                   "per edge cell would take many times the build (--split-edges on to split "
                   "them)"});
    }
  }
  options.split_edges = split != "off";
  options.split_contested = split == "on" || split == "probe";
  options.probe_contested = split == "probe";
  options.threads = build.threads;
  options.max_memory_bytes = static_cast<std::uint64_t>(
      build.max_memory_gib * static_cast<double>(std::uint64_t{1} << 30U));
  InterruptGuard interrupt;
  options.cancel = &interrupt.flag();
  const bool terminal = isatty(STDERR_FILENO) == 1;
  // One progress line per phase (the draws, the split of the edge cells, the draws again and
  // the finer split), on a terminal.
  const char* phase = nullptr;
  const auto progress = [&](const char* what, std::uint64_t done, std::uint64_t total,
                            double elapsed) {
    if (!terminal || done == 0) {
      return;
    }
    if (phase != nullptr && phase != what) {
      std::fputc('\n', stderr);
    }
    phase = what;
    const double rate = static_cast<double>(done) / std::max(elapsed, 1e-9);
    std::fprintf(stderr, "\r  %5.1f%%  %s %llu/%llu  %.0f/s  ETA %.0f s   ",
                 100.0 * static_cast<double>(done) / static_cast<double>(total), what,
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                 rate, static_cast<double>(total - done) / rate);
  };
  options.on_progress = [&](std::uint64_t done, std::uint64_t total, double elapsed) {
    progress("configurations", done, total, elapsed);
  };
  options.on_split_progress = [&](std::uint64_t done, std::uint64_t total, double elapsed) {
    progress("edge cells split", done, total, elapsed);
  };
  options.on_redraw_progress = [&](std::uint64_t done, std::uint64_t total, double elapsed) {
    progress("configurations drawn again", done, total, elapsed);
  };
  options.on_fine_progress = [&](std::uint64_t done, std::uint64_t total, double elapsed) {
    progress("sub-cells split finer", done, total, elapsed);
  };
  const Map4dGrid grid = plan_map4d_grid(arm->chain(), symmetry, options);
  std::cerr << "map: 4-D, " << grid.z_cells << " z x " << grid.tilt_cells << " tilt x "
            << grid.planar_cells << " x " << grid.planar_cells << " planar"
            << (grid.roll_cells > 1 ? " x " + std::to_string(grid.roll_cells) + " roll" : "")
            << " = " << grid.cell_count() << " cells (step " << format_number(grid.position_step_m)
            << " m, " << format_number(180.0 / grid.tilt_cells) << " deg tilt), "
            << (grid.joint1_bins > 1 ? std::to_string(grid.joint1_bins) + " first-joint bins, "
                                     : "")
            << format_fixed(static_cast<double>(grid.cell_count()) * 4.0 / (1U << 20U), 1)
            << " MiB, collision " << arm->collision() << '\n';
  const double draws = args.configurations > 0
                           ? static_cast<double>(args.configurations)
                           : std::ceil(args.per_cell * static_cast<double>(grid.cell_count()));
  std::cerr << "work: " << format_number(draws) << " random configurations"
            << (args.configurations > 0 ? "" : " (" + format_number(args.per_cell) + " per cell)")
            << ", each one forward kinematics and at most one collision check\n";
  const int refine = args.refine == "on" ? 1 : (args.refine == "off" ? 0 : -1);
  // With an evaluation, the map is written once evaluated (the evaluation is recorded in it).
  Map4dBuildResult result =
      pipeline::build_map4d(*arm, options, build.evaluate > 0 ? std::string() : output, refine);
  if (phase != nullptr) {
    std::fputc('\n', stderr);
  }
  if (!result.complete) {
    std::cerr << "interrupted: " << result.map.configurations_sampled
              << " configurations drawn; nothing written (a 4-D build keeps no checkpoint)\n";
    return kExitInterrupted;
  }
  const std::uint64_t reachable = reachable_cells(result.map);
  std::cerr << "built in " << format_fixed(result.seconds, 2)
            << " s: " << result.map.configurations_sampled << " configurations ("
            << format_fixed(static_cast<double>(result.map.configurations_sampled) /
                                std::max(result.seconds, 1e-9),
                            0)
            << "/s), " << result.checks << " collision checks";
  if (result.refined > 0) {
    std::cerr << "; " << result.refined << " edge cells decided by IK (" << result.added
              << " added, " << result.removed << " removed)";
  }
  if (result.subcells_solved > 0) {
    std::cerr << "; " << result.split << " edge cells split into " << map4d_subcells_per_cell(grid)
              << " sub-cells each (" << result.subcells_solved << " sub-cell centres solved)";
  }
  if (result.fine_solved > 0) {
    std::cerr << "; " << result.fine << " sub-cells on the edge split finer (" << result.fine_solved
              << " centres solved)";
  }
  if (result.probed > 0) {
    std::cerr << "; " << result.probed << " finer sub-cells decided by probe points";
  }
  std::cerr << '\n';
  if (result.outside > 0) {
    std::cerr << "warning: " << result.outside
              << " configurations put the tool outside the grid; their poses read unreachable\n";
  }
  if (build.evaluate > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    const EvaluationResult r = pipeline::evaluate_accuracy(
        *arm, result.map, pipeline::evaluation_options(build.evaluate, 1, build.threads));
    result.map.metadata.evaluations = evaluation_records(r, 1, pipeline::exact_answer(*arm));
    std::cerr << "evaluated in "
              << format_fixed(
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                     2)
              << " s on " << r.uniform.total() << " uniform and " << r.forward_kinematics.total()
              << " fk poses\n";
    io::save_map4d(result.map, output);
  }
  std::cout << "wrote " << output << ": " << grid.cell_count() << " cells, " << reachable
            << " reachable ("
            << format_fixed(100.0 * static_cast<double>(reachable) /
                                static_cast<double>(std::max<std::uint64_t>(grid.cell_count(), 1)),
                            1)
            << "%)\n";
  print_recorded_evaluations(result.map.metadata.evaluations);
  return kExitOk;
}

}  // namespace reuleaux::cli
