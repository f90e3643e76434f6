// The commands of packsim_render, registered on the CLI in one call so src/cli/main.cpp
// stays a few lines: render (more to come: figures, landscape, report), and the [render]
// frames of packsim run:
//   auto extra = packsim::render::add_commands(app);   // before app.parse
//   if (extra->parsed()) return extra->run();          // inside main's try block
//   run_options.extension = packsim::render::make_frame_recorder;
#pragma once

#include <memory>

#include <CLI/CLI.hpp>

#include "render/frame_recorder.h"

namespace packsim::render {

class Commands {
 public:
  virtual ~Commands() = default;
  // True when one of these commands was given.
  virtual bool parsed() const = 0;
  // Runs it; bad input throws InputError (exit 2), failures std::exception (exit 1).
  virtual int run() = 0;
};

std::unique_ptr<Commands> add_commands(CLI::App& app);

}  // namespace packsim::render
