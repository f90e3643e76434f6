#include "render/frame_recorder.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.h"
#include "render/gnuplot.h"
#include "render/scene.h"
#include "scenario/diagnostics.h"
#include "scenario/number_format.h"
#include "scenario/validate.h"

extern char** environ;

namespace packsim::render {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad_key(const ScenarioSpec& spec, const std::string& key, const std::string& message) {
  Diagnostics d;
  d.error(location_of(spec, key), key, message);
  throw InputError{d};
}

// The parsers' sentences start "--view: expected ..."; a scenario key "must be ...".
std::string as_key_message(const std::string& what) {
  const std::size_t at = what.find("expected ");
  return at == std::string::npos ? what : "must be " + what.substr(at + 9);
}

// Runs a program with arguments (no shell, so paths need no quoting); its exit status.
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool same_state(const Snapshot& a, const Snapshot& b) {
  if (a.particles.size() != b.particles.size()) return false;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const ParticleRecord &p = a.particles[i], &q = b.particles[i];
    if (p.position_m != q.position_m || p.orientation.coeffs() != q.orientation.coeffs()) return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<RunExtension> make_frame_recorder(const PreparedRun& run, const std::string& dir) {
  if (!run.spec.render.interval_s) return nullptr;
  return std::make_unique<FrameRecorder>(run, dir);
}

FrameRecorder::FrameRecorder(const PreparedRun& run, std::string dir) : run_(run), dir_(std::move(dir)) {
  const RenderSpec& r = run.spec.render;
  try {
    view_ = parse_view(r.view);
  } catch (const std::invalid_argument& e) {
    bad_key(run.spec, "render.view", as_key_message(e.what()));
  }
  color_ = parse_color_by(r.color_by);
  // The analysis labels (structure, node distances) exist only once the run has ended.
  if (color_.by == ColorBy::Structure || color_.by == ColorBy::Column) {
    bad_key(run.spec, "render.color_by",
            "must be auto, type, height or none during a run (got \"" + r.color_by +
                "\"); the analysis columns exist only at the end: packsim render RUN_DIR/packing.dump --color-by " +
                r.color_by);
  }
  // The camera frames the container, so it holds still while the bed grows.
  const Scene empty = build_scene(Snapshot{}, {}, &run.container);
  camera_ = frame_camera(view_, empty.extent, r.width_px, r.height_px);
  movie_ = r.movie;
}

std::vector<Rgb> FrameRecorder::colors(const Snapshot& snapshot) const {
  if (color_.by == ColorBy::Height) {
    // Fixed to the container's height, so a colour means one height in every frame.
    const double lo = run_.container.bounds_m().lo.z(), hi = run_.container.rim_height_m();
    std::vector<Rgb> out;
    for (const ParticleRecord& p : snapshot.particles) out.push_back(viridis((p.position_m.z() - lo) / (hi - lo)));
    return out;
  }
  DumpFrame frame;
  frame.snapshot = snapshot;
  return particle_colors(frame, color_).rgb;
}

void FrameRecorder::write_frame(const Snapshot& snapshot) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frames_);
  const std::string folder = dir_ + "/frames";
  if (frames_ == 0) fs::create_directories(folder);
  // While everything sleeps nothing moves: the frame is the last one again.
  if (frames_ == 0 || !same_state(snapshot, last_snapshot_)) {
    if (!renderer_) renderer_ = std::make_unique<Renderer>();
    const Scene scene = build_scene_for_run(snapshot, colors(snapshot), &run_);
    RenderSettings settings;
    settings.supersample = run_.spec.render.supersample;
    last_png_ = encode_png(renderer_->render(scene, camera_, settings));
    last_snapshot_ = snapshot;
  }
  write_file_atomically(folder + "/" + name, last_png_);
  last_time_s_ = snapshot.time_s;
  ++frames_;
}

void FrameRecorder::on_render_frame(const Snapshot& snapshot) { write_frame(snapshot); }

void FrameRecorder::finish(const RunResult& result) {
  // The final state ends the movie, unless the last frame already shows it.
  if (result.final_snapshot.time_s > last_time_s_ || frames_ == 0) write_frame(result.final_snapshot);
  if (movie_) write_movie();
}

void FrameRecorder::write_movie() {
  const std::string ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty()) {
    movie_note_ = " (no movie: ffmpeg is not installed)";
    std::fprintf(stderr, "render: no movie.mp4: ffmpeg is not on the PATH (the frames are in %s/frames/)\n", dir_.c_str());
    return;
  }
  // H.264 in yuv420p plays everywhere; it needs even sizes, hence the pad.
  const std::string partial = dir_ + "/movie.mp4.partial";
  const int status = run_program({ffmpeg, "-loglevel", "error", "-y", "-framerate", shortest_number(run_.spec.render.fps),
                                  "-i", dir_ + "/frames/%06d.png", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v",
                                  "libx264", "-pix_fmt", "yuv420p", "-f", "mp4", partial});
  if (status != 0) {
    fs::remove(partial);
    movie_note_ = " (no movie: ffmpeg failed)";
    std::fprintf(stderr, "render: ffmpeg failed (status %d); the frames are in %s/frames/\n", status, dir_.c_str());
    return;
  }
  fs::rename(partial, dir_ + "/movie.mp4");
  movie_note_ = " movie.mp4";
}

std::string FrameRecorder::files() const {
  return " frames/ (" + std::to_string(frames_) + ")" + (movie_ ? movie_note_ : "");
}

}  // namespace packsim::render
