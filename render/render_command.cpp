#include "render/render_command.h"

#include <chrono>
#include <cstdio>

#include "io/atomic_file.h"
#include "render/command_input.h"
#include "render/draw_packing.h"

namespace packsim::render {

int render_command(const RenderOptions& options) {
  // Every input is checked before the OpenGL context exists or a byte is written.
  DrawOptions draw;
  draw.size = options.size;
  draw.view = options.view;
  draw.color_by = options.color_by;
  draw.clip = options.clip;
  draw.fit = options.fit;
  draw.supersample = options.supersample;
  draw.shadows = options.shadows;
  draw.ambient_occlusion = options.ambient_occlusion;
  const DrawRequest request = parse_draw_options(draw);
  check_output_file(options.out, options.force, "-o", ".png");
  DumpFrame frame = read_dump_frame(options.dump_path, options.frame);
  std::string scenario_used;
  const std::optional<PreparedRun> run =
      scenario_for_dump(options.dump_path, options.scenario_path, options.sets, &scenario_used);

  const auto start = std::chrono::steady_clock::now();
  const Drawing drawing = draw_packing(std::move(frame), run ? &*run : nullptr, request);
  write_file_atomically(options.out, encode_png(drawing.image));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("wrote %s: %d x %d, %zu spheres, %zu dice%s, view %s, colour by %s | %.2f s\n", options.out.c_str(),
              request.width_px, request.height_px, drawing.spheres, drawing.dice,
              options.clip ? (" (" + std::to_string(drawing.cut_away) + " cut away)").c_str() : "",
              options.view.c_str(), drawing.legend.c_str(), seconds);
  std::printf("container: %s\n", run ? (run->container.kind() + " from " + scenario_used).c_str()
                                     : "none (no --scenario and no scenario.resolved.toml beside the dump)");
  return 0;
}

}  // namespace packsim::render
