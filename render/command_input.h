// Input checks shared by the render, figures, landscape and report commands. Every problem
// is bad input (exit 2) thrown as InputError with one sentence naming the file or option,
// what was expected and what was found, before anything is written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/lammps_dump.h"
#include "run/output_file.h"  // check_output_file, folder_is_writable
#include "run/prepare_run.h"
#include "scenario/diagnostics.h"

namespace packsim::render {

// Throws InputError: "<where>: error: <sentence>". `where` is a file or "packsim <command>".
[[noreturn]] void bad_input(const std::string& where, const std::string& sentence);

// Frame `index` of a LAMMPS dump (0 the first, -1 the last, -2 the one before...). A missing
// file, a malformed dump (with its line) and an index out of range are bad input.
DumpFrame read_dump_frame(const std::string& path, int index = -1);
// Every frame of a LAMMPS dump, oldest first; bad input as for read_dump_frame.
std::vector<DumpFrame> read_dump_frames(const std::string& path);

// The scenario a packing came from: `scenario_path` with `sets` when given, else
// scenario.resolved.toml next to the dump when there is one (`used_path` says which), else
// nothing. Bad scenarios throw InputError as `packsim run` would.
std::optional<PreparedRun> scenario_for_dump(const std::string& dump_path, const std::optional<std::string>& scenario_path,
                                             const std::vector<std::string>& sets, std::string* used_path = nullptr);

// "WIDTHxHEIGHT" in pixels, each 16 ... 8192. `option` names the option in the message.
void parse_size(const std::string& text, const std::string& option, int& width_px, int& height_px);

}  // namespace packsim::render
