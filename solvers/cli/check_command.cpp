// twinflume check SCENE.toml: validates a scene and prints what a coastal engineer checks first.
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/scene_input.hpp"
#include "cli/wave_summary.hpp"
#include "core/scene/run_size.hpp"
#include "core/waves/theory_prediction.hpp"

namespace tf::cli {
namespace {

int check(const std::string& file) {
  const SceneInput in = read_scene(file);
  const Scene& s = in.scene;
  const Flume& f = s.flume;
  std::printf("scene: %s (benchmark %s), %s\n", s.name.c_str(), s.benchmark.c_str(), file.c_str());
  if (!s.description.empty()) std::printf("  %s\n", s.description.c_str());
  for (std::size_t i = 1; i < s.source_files.size(); ++i)
    std::printf("  extends %s\n", s.source_files[i].c_str());
  std::printf("flume: x from %g to %g m, still water at y = %g m, depth at the paddle %g m "
              "(deepest %g m), %s\n",
              f.x_begin(), f.x_end(), f.still_water_level, f.paddle_depth(), f.max_depth(),
              f.right_wall ? "wall at the right end" : "open right end");
  std::printf("paddle: %s\n", in.paddle->describe().c_str());
  std::printf("  excursion x = %.4f to %.4f m, stroke %.4f m, peak speed %.3f m/s\n",
              in.paddle_range.min_x, in.paddle_range.max_x,
              in.paddle_range.max_x - in.paddle_range.min_x, in.paddle_range.max_speed);
  for (const auto& l : wave_summary(s)) std::printf("%s\n", l.c_str());
  std::printf("time: %g to %g s; dx = %g m (%.1f spacings over the paddle depth)\n", s.time.start,
              s.time.end, s.dx, f.paddle_depth() / s.dx);
  // What a run at this dx will hold, to plan runs before making them (run_size.hpp).
  const double points = estimated_fluid_points(s, s.dx);
  std::printf("size at dx = %g m: about %.0f fluid points (initial water area %.4g m2 / dx^2); "
              "memory at least %.0f MB for sph, %.0f MB for pfem\n",
              s.dx, points, points * s.dx * s.dx, points * bytes_per_fluid_point("sph") / 1e6,
              points * bytes_per_fluid_point("pfem") / 1e6);
  for (const auto& g : s.gauges) {
    std::printf("gauge %s: x = %g m%s, still depth %.4g m", g.name.c_str(), g.x,
                g.on_right_wall ? " (on the right wall: the run-up)" : "", f.depth(g.x));
    if (auto t = wave_arrival_time(s, g.x)) std::printf(", wave arrives at t = %.2f s", *t);
    std::printf("\n");
  }
  for (const auto& p : s.probes)
    std::printf("probe %s: (%g, %g) on %s\n", p.name.c_str(), p.point.x(), p.point.y(), p.face.c_str());
  for (const auto& o : s.obstacles)
    std::printf("obstacle %s: %zu vertices\n", o.name.c_str(), o.vertices.size());
  if (s.assumed.empty()) std::printf("assumed: none\n");
  for (const auto& [key, why] : s.assumed) std::printf("assumed %s: %s\n", key.c_str(), why.c_str());
  std::printf("ok\n");
  return kExitOk;
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = add_command(app, "check",
                              "Validate a scene file and print its summary (depth, kh, wavelength, "
                              "paddle stroke, arrival of the wave at each gauge, assumed values)",
                              [file] { return check(*file); });
  cmd->add_option("scene", *file, "scene file (TOML)")->required();
}

}  // namespace tf::cli
