// The energy study's output folder (--out DIR) as a resumable record of its
// runs (issue 33): DIR/energy_settings.txt holds the settings that change the
// results; each finished run leaves its series CSV and then its summary,
// DIR/energy_<method>_N<N>.json, written atomically. A resumed study replays
// the runs with a summary and simulates the others, so that a study killed
// with kill -9 and resumed leaves the files of an uninterrupted one (the
// summaries' wall_s apart).
#pragma once
#include <optional>
#include <string>

#include "apps/studies/energy_study.hpp"

namespace whip::studies {

// Opens DIR (created and locked by the caller) for a study with these settings lines: one without an energy study, or
// (force) one whose energy files are replaced, or (resume) one holding the same
// settings. Throws InputError naming the folder, or the first setting that differs.
void open_energy_folder(const std::string& dir, const std::string& settings, bool resume, bool force);

std::string energy_record_path(const std::string& dir, EnergyMethod method, int nodes);
void write_energy_record(const std::string& path, const EnergyRun& run, const std::string& settings);
// The run of a complete record, or nothing when there is none; InputError when
// the record is unreadable or of other settings.
std::optional<EnergyRun> read_energy_record(const std::string& path, const std::string& settings);

}  // namespace whip::studies
