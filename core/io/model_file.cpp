#include "core/io/model_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/mjcf_import.hpp"

namespace whip {

const char* to_string(ModelFileFormat format) { return format == ModelFileFormat::mjcf ? "MJCF" : "JSON"; }

std::string read_model_text(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("model file '': expected the path of a JSON or MJCF model file");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(fmt::format("model file '{}' does not exist: expected a JSON or MJCF file", path));
  if (fs::is_directory(st)) throw InputError(fmt::format("model file '{}' is a folder: expected a JSON or MJCF file", path));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("model file '{}' is not a regular file (a device, FIFO or socket): expected a JSON or "
                                 "MJCF file",
                                 path));
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(fmt::format("model file '{}' cannot be read: {}", path, ec.message()));
  if (static_cast<std::int64_t>(size) > max_model_file_bytes)
    throw InputError(fmt::format("model file '{}' has {} bytes: expected at most {} (a model file, not data)", path, size,
                                 max_model_file_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("model file '{}' cannot be read: expected a readable JSON or MJCF file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("model file '{}' cannot be read: expected a readable JSON or MJCF file", path));
  return ss.str();
}

ModelFileFormat detect_model_format(const std::string& text, const std::string& source) {
  std::size_t i = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;  // a UTF-8 byte-order mark
  i = text.find_first_not_of(" \t\r\n", i);
  if (i == std::string::npos)
    throw InputError(fmt::format("model file '{}' is empty: expected a JSON ('{{') or MJCF ('<') model", source));
  if (text[i] == '{') return ModelFileFormat::json;
  if (text[i] == '<') return ModelFileFormat::mjcf;
  throw InputError(fmt::format("model file '{}' starts with '{}': expected a JSON ('{{') or MJCF ('<') model", source,
                               text.substr(i, 20).substr(0, text.substr(i, 20).find_first_of("\r\n"))));
}

bool is_mjcf_file(const std::string& path) {
  return detect_model_format(read_model_text(path), path) == ModelFileFormat::mjcf;
}

LoadedModel load_model(const std::string& path, const ModelFileOptions& options) {
  const std::string text = read_model_text(path);
  LoadedModel r;
  r.format = detect_model_format(text, path);
  if (r.format == ModelFileFormat::mjcf) {
    MjcfImport imported = import_mjcf(text, path, MjcfImportOptions{options.arm_joints, options.strict});
    r.warning = imported.warning;
    r.config = std::move(imported.config);
    r.config.description = fmt::format("model file '{}': {}", path, r.config.description);
    return r;
  }
  if (options.arm_joints || options.strict)
    throw InputError(fmt::format("{} with the JSON model file '{}': expected an MJCF model file",
                                 options.arm_joints ? "arm_joints" : "strict", path));
  r.config = parse_model_json(text, path);
  r.config.description = r.config.description.empty() ? fmt::format("model file '{}'", path)
                                                       : fmt::format("model file '{}': {}", path, r.config.description);
  return r;
}

}  // namespace whip
