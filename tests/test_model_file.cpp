// The one model loader (core/io/model_file.hpp): the format comes from the
// content, MJCF and JSON files load as their own parsers read them, and what
// is not a regular model file is one InputError naming the path.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/io/mjcf_import.hpp"
#include "core/io/model_file.hpp"
#include "tests/model_compare.hpp"

using namespace whip;

namespace {

const std::string kData = WHIP_TEST_DATA_DIR;

std::string temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "whip_test_model_file";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST_CASE("load_model: the format comes from the first non-blank character", "[model_file]") {
  CHECK(detect_model_format("{}", "s") == ModelFileFormat::json);
  CHECK(detect_model_format(" \n\t{", "s") == ModelFileFormat::json);
  CHECK(detect_model_format("\xEF\xBB\xBF<mujoco/>", "s") == ModelFileFormat::mjcf);
  CHECK(detect_model_format("\r\n  <?xml version='1.0'?>", "s") == ModelFileFormat::mjcf);
  CHECK_THROWS_WITH(detect_model_format("   ", "m.txt"), Catch::Contains("'m.txt' is empty"));
  CHECK_THROWS_WITH(detect_model_format("nodes: 3\nmore", "m.txt"),
                    Catch::Contains("starts with 'nodes: 3': expected a JSON ('{') or MJCF ('<') model"));
}

TEST_CASE("load_model: an MJCF file under any name equals the MJCF import", "[model_file]") {
  const std::string n10 = kData + "/1_2D_model_w_N10.xml";
  const MjcfImport direct = load_mjcf_file(n10);
  std::ifstream in(n10, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const LoadedModel renamed = load_model(temp_file("n10.json", text));
  CHECK(renamed.format == ModelFileFormat::mjcf);
  CHECK_THAT(renamed.warning, Catch::Contains("contacts dropped"));
  CHECK(whip::test::max_model_difference(renamed.config.build(), direct.config.build()) == 0.0);
  CHECK_THROWS_WITH(load_model(n10, ModelFileOptions{std::nullopt, true}), Catch::Contains("contacts dropped"));
}

TEST_CASE("load_model: JSON files, and MJCF options refused for them", "[model_file]") {
  const std::string path = temp_file("whip.xml", "\n{\"whip\": {\"nodes\": 3, \"length\": 0.1, \"mass\": 0.1}}");
  const LoadedModel r = load_model(path);
  CHECK(r.format == ModelFileFormat::json);
  CHECK(r.config.build().nv == 3);
  CHECK(r.config.description == "model file '" + path + "'");
  CHECK_THROWS_WITH(load_model(path, ModelFileOptions{2, false}),
                    Catch::Contains("arm_joints with the JSON model file") && Catch::Contains("expected an MJCF"));
  CHECK_THROWS_WITH(load_model(path, ModelFileOptions{std::nullopt, true}), Catch::Contains("strict with the JSON"));
}

TEST_CASE("load_model: only a regular file is read", "[model_file]") {
  CHECK_THROWS_AS(load_model(""), InputError);
  CHECK_THROWS_WITH(load_model(kData), Catch::Contains("is a folder"));
  CHECK_THROWS_WITH(load_model(kData + "/missing.xml"), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(load_model("/dev/zero"), Catch::Contains("not a regular file"));
  const auto fifo = std::filesystem::temp_directory_path() / "whip_test_model_file_fifo";
  std::remove(fifo.c_str());
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(load_model(fifo.string()), Catch::Contains("not a regular file"));
  std::remove(fifo.c_str());
}
