// The one loader of model files, for the CLI (--model) and Python
// (Model.from_file): a JSON model file (core/presets.hpp) or an MJCF file
// (core/io/mjcf_import.hpp), told apart by the content, not the name: the first
// non-blank character is '{' for JSON and '<' for MJCF. Only a regular file of
// at most max_model_file_bytes is read, so that /dev/zero or a FIFO is refused
// at once instead of growing or blocking.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/presets.hpp"

namespace whip {

enum class ModelFileFormat { json, mjcf };
const char* to_string(ModelFileFormat format);

// The MJCF import's options (core/io/mjcf_import.hpp); given for a JSON file they are an InputError.
struct ModelFileOptions {
  std::optional<int> arm_joints;  // the hinges before the whip; default: those of bodies named like an arm
  bool strict = false;            // dropped contacts are an error, not a warning
};

struct LoadedModel {
  ModelConfig config;  // description: "model file 'PATH'" and the file's own description, if any
  ModelFileFormat format = ModelFileFormat::json;
  std::string warning;  // empty, or the MJCF import's one line about dropped contacts
};

// The largest model file read (a 100,000-node MJCF file is about 40 MB).
constexpr std::int64_t max_model_file_bytes = 256LL << 20;

// The whole file, or InputError naming the path: missing, not a regular file, larger than the cap, unreadable.
std::string read_model_text(const std::string& path);
// The format of a model file's text, or InputError naming `source` when it is neither.
ModelFileFormat detect_model_format(const std::string& text, const std::string& source);
// Whether the file's content is MJCF (InputError as read_model_text when it cannot be read).
bool is_mjcf_file(const std::string& path);
// Reads, detects and parses a model file.
LoadedModel load_model(const std::string& path, const ModelFileOptions& options = {});

}  // namespace whip
