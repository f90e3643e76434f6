// FrameRecorder: the [render] section of a scenario. During `packsim run` it draws a frame
// every render.interval of simulated time into RUN_DIR/frames/000000.png, 000001.png, ...,
// draws the final state as the last frame, and at the end encodes RUN_DIR/movie.mp4 with
// ffmpeg where ffmpeg is installed. A scenario without render.interval gets no recorder, so
// no OpenGL context is ever created.
#pragma once

#include <memory>
#include <string>

#include "render/camera.h"
#include "render/colors.h"
#include "render/renderer.h"
#include "run/run_command.h"

namespace packsim::render {

// The RunExtensionFactory of packsim run (run/run_command.h): nullptr without render.interval.
// Throws InputError at the key's location for a render.view or render.color_by it cannot use.
std::unique_ptr<RunExtension> make_frame_recorder(const PreparedRun& run, const std::string& dir);

class FrameRecorder : public RunExtension {
 public:
  FrameRecorder(const PreparedRun& run, std::string dir);
  void on_render_frame(const Snapshot& snapshot) override;
  void finish(const RunResult& result) override;
  std::string files() const override;
  int frames() const { return frames_; }

 private:
  void write_frame(const Snapshot& snapshot);
  std::vector<Rgb> colors(const Snapshot& snapshot) const;
  void write_movie();

  const PreparedRun& run_;
  std::string dir_;
  ViewSpec view_;
  ColorChoice color_;
  std::unique_ptr<Renderer> renderer_;  // made at the first frame
  Camera camera_;                       // frames the container: fixed for the whole movie
  int frames_ = 0;
  double last_time_s_ = -1;
  Snapshot last_snapshot_;
  std::string last_png_;
  bool movie_ = false;
  std::string movie_note_;
};

}  // namespace packsim::render
