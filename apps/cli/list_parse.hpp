// Comma-separated lists of numbers on the command line: "0.1,0,-2.5e-3".
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip::cli {

// Parses `text` as a comma-separated list of finite numbers. `what` names the
// option in error messages (e.g. "--q"). Throws whip::InputError naming the bad
// item, e.g. "--q item 3 'abc' is not a number: expected a comma-separated list of numbers".
std::vector<double> parse_list(const std::string& text, const std::string& what);

// A list of runs (--dampings, --dts, --rtols): parse_list() with every value distinct.
std::vector<double> parse_distinct_list(const std::string& text, const std::string& what);
// InputError "--dampings repeats 0.001: expected distinct values" unless they are.
void require_distinct(const std::vector<double>& values, const std::string& what);

// One finite number, e.g. the value of --length: throws whip::InputError
// "--length 'abc' is not a number: expected a finite number" otherwise.
double parse_number(const std::string& text, const std::string& what);
// One integer, e.g. the value of --nodes.
int parse_integer(const std::string& text, const std::string& what);

// A list of whip node counts, the value of --node-counts everywhere: comma-separated
// items, each an integer N or a range A:B (every N from A to B), 1 <= N <= `max`.
// Throws whip::InputError naming the bad item ("--node-counts item 2 '5:2': expected ...").
std::vector<int> parse_node_counts(const std::string& text, const std::string& what, int max);

// parse_list() plus a length check: throws whip::InputError
// "--q has 3 values: expected 10 (the model's DOF)" unless it has `expected` items.
Eigen::VectorXd parse_vector(const std::string& text, const std::string& what, int expected,
                             const std::string& expected_meaning = "the model's DOF");

}  // namespace whip::cli
