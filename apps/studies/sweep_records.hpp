// The sweep's files in DIR (apps/studies/sweep_study.hpp): spec.json, the
// record shards records/r<rank>-w<worker>-a<attempt>.jsonl, and the merged
// table.csv, table.json and summary.json.
#pragma once
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace whip::studies {

struct SweepRecords {
  std::map<long, nlohmann::json> by_index;  // the first complete record of each index
  long torn = 0;                            // incomplete last lines (a killed worker), to be redone
  long duplicates = 0;                      // further complete records of an index already held
  int last_attempt = 0;                     // the highest attempt number of the shard files
};

// Every complete record in DIR/records/ (a line that ends in a newline and
// parses as an object with an index in 0..points-1).
SweepRecords read_sweep_records(const std::string& out_dir, long points);
// The shard a worker of this attempt appends to.
std::string sweep_shard_path(const std::string& out_dir, int rank, int worker, int attempt);
// Checks, reading only, that DIR may take this sweep: a new folder, an empty
// one, or (resume) one holding the same spec. Throws InputError otherwise.
void check_sweep_folder(const std::string& out_dir, const std::string& canonical_spec, bool resume);
// Creates DIR and DIR/records, and writes DIR/spec.json unless it is there.
void write_sweep_spec(const std::string& out_dir, const std::string& canonical_spec);

}  // namespace whip::studies
