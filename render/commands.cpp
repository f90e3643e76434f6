#include "render/commands.h"

#include "render/figures_command.h"
#include "render/render_command.h"

namespace packsim::render {

namespace {

class RegisteredCommands : public Commands {
 public:
  explicit RegisteredCommands(CLI::App& app) {
    render_ = app.add_subcommand("render", "Draw a packing as a PNG (offscreen OpenGL; docs/rendering.md).");
    RenderOptions& r = render_options_;
    render_->add_option("packing", r.dump_path, "LAMMPS dump (packing.dump, trajectory.dump)")->required();
    render_->add_option("--scenario", r.scenario_path,
                        "Scenario of the run, for the container (default: scenario.resolved.toml beside the dump)");
    render_->add_option("--set", r.sets, "Override a scenario key, as for run");
    render_->add_option("--view", r.view, "top, side, iso or az=DEG,el=DEG[,fov=DEG][,zoom=X]")->capture_default_str();
    render_->add_option("--color-by", r.color_by, "auto, structure, type, height, none or a dump column")
        ->capture_default_str();
    render_->add_option("--size", r.size, "WIDTHxHEIGHT in pixels")->capture_default_str();
    render_->add_option("--clip", r.clip, "Cut away particles: x<V, y>V, A,B,C<V (metres)");
    render_->add_option("--fit", r.fit, "Frame all (container and particles) or particles")->capture_default_str();
    render_->add_option("--frame", r.frame, "Dump frame: 0 the first, -1 the last")->capture_default_str();
    render_->add_option("--supersample", r.supersample, "Anti-aliasing: render k x k pixels per pixel (1-4)")
        ->capture_default_str();
    render_->add_flag("!--no-shadows", r.shadows, "No shadow of the key light");
    render_->add_flag("!--no-ao", r.ambient_occlusion, "No ambient occlusion");
    render_->add_option("-o,--out", r.out, "PNG file to write")->required();
    render_->add_flag("--force", r.force, "Replace an existing output file");

    figures_ = app.add_subcommand("figures", "The paper's plots (Figs. 4, A2b, A3b, A4b) from run directories, with gnuplot.");
    FiguresOptions& f = figures_options_;
    figures_->add_option("runs", f.run_dirs, "Run directories (several for Fig. A4b: one point per run)")->required();
    figures_->add_option("-o,--out", f.out, "Folder for NAME.dat, NAME.gp, NAME.png (default RUN_DIR/figures)");
    figures_->add_option("--size", f.size, "WIDTHxHEIGHT of each PNG")->capture_default_str();
    figures_->add_flag("--force", f.force, "Replace existing figure files");
  }

  bool parsed() const override { return render_->parsed() || figures_->parsed(); }

  int run() override {
    if (render_->parsed()) return render_command(render_options_);
    if (figures_->parsed()) return figures_command(figures_options_);
    return 1;
  }

 private:
  CLI::App* render_ = nullptr;
  RenderOptions render_options_;
  CLI::App* figures_ = nullptr;
  FiguresOptions figures_options_;
};

}  // namespace

std::unique_ptr<Commands> add_commands(CLI::App& app) { return std::make_unique<RegisteredCommands>(app); }

}  // namespace packsim::render
