#include "render/commands.h"

#include "render/figures_command.h"
#include "render/landscape_command.h"
#include "render/render_command.h"
#include "render/report_command.h"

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

    landscape_ = app.add_subcommand(
        "landscape", "Potential energy of one more sphere over the bed (paper Fig. 3b): contour map and CSV.");
    LandscapeOptions& l = landscape_options_;
    landscape_->add_option("packing", l.dump_path, "LAMMPS dump of a sphere packing")->required();
    landscape_->add_option("--scenario", l.scenario_path,
                           "Scenario of the run, for the container (default: scenario.resolved.toml beside the dump)");
    landscape_->add_option("--set", l.sets, "Override a scenario key, as for run");
    landscape_->add_option("--frame", l.frame, "Dump frame: 0 the first, -1 the last")->capture_default_str();
    landscape_->add_option("--step", l.step_d, "Grid spacing in diameters")->capture_default_str();
    landscape_->add_option("--fit", l.fit, "particles (the bed and 1.5 d around) or all (the container)")
        ->capture_default_str();
    landscape_->add_option("--size", l.size, "WIDTHxHEIGHT of the PNG")->capture_default_str();
    landscape_->add_option("-o,--out", l.out, "PNG to write; the CSVs and script go beside it")->required();
    landscape_->add_flag("--force", l.force, "Replace existing output files");

    report_ = app.add_subcommand("report", "One self-contained HTML page of a run: scenario, numbers next to the paper's, "
                                           "renders, figures.");
    report_->add_option("run", report_options_.run_dir, "Run directory")->required();
    report_->add_option("-o,--out", report_options_.out, "HTML file (default RUN_DIR/report.html)");
    report_->add_flag("--force", report_options_.force, "Replace an existing page");
  }

  bool parsed() const override {
    return render_->parsed() || figures_->parsed() || landscape_->parsed() || report_->parsed();
  }

  int run() override {
    if (render_->parsed()) return render_command(render_options_);
    if (figures_->parsed()) return figures_command(figures_options_);
    if (landscape_->parsed()) return landscape_command(landscape_options_);
    if (report_->parsed()) return report_command(report_options_);
    return 1;
  }

 private:
  CLI::App* render_ = nullptr;
  RenderOptions render_options_;
  CLI::App* figures_ = nullptr;
  FiguresOptions figures_options_;
  CLI::App* landscape_ = nullptr;
  LandscapeOptions landscape_options_;
  CLI::App* report_ = nullptr;
  ReportOptions report_options_;
};

}  // namespace

std::unique_ptr<Commands> add_commands(CLI::App& app) { return std::make_unique<RegisteredCommands>(app); }

}  // namespace packsim::render
