#pragma once
// Every value the command line takes passes through here, so that every option refuses the
// same things in the same words ("command line: field '--from': 'nan' is not finite") with
// exit status 1 (input error, cli/exit_codes.hpp): numbers (finite, within their bounds),
// NAME=VALUE assignments (known names, each at most once) and x,y,z vectors. What is wrong
// with the shape of a command line (an unknown or missing option) is CLI11's: a usage error.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sinew/input_limits.hpp"
#include "sinew/math/spatial.hpp"
#include "sinew/model/model.hpp"

namespace sinew::cli {

// Any finite value, for options whose range is checked later against the model.
inline constexpr limits::Bounds kAnyFinite{-1.7e308, 1.7e308, ""};

// A number option: the text must be a finite number (io/parse_number.hpp) within `bounds`,
// which are in the option's own unit (e.g. degrees); checked as it is parsed.
CLI::Option* add_number(CLI::App& command, const std::string& name, double& value, const std::string& description,
                        const limits::Bounds& bounds);
// A whole-number option within [lowest, highest].
CLI::Option* add_whole_number(CLI::App& command, const std::string& name, int& value, const std::string& description,
                              long lowest, long highest);

// True when the option was given on the command line.
bool given(const CLI::Option* option);

// One NAME=VALUE of a coordinate (--set GH.z=30, --torque UH=8).
struct CoordinateValue {
  int coordinate = -1;  // Model::coordinates index
  double value = 0.0;   // in the option's unit, within its bounds
  std::string text;     // as given, for messages
};
// Parses every assignment of `option`: NAME must be a coordinate of the model (a user one when
// `user_only`), each at most once; VALUE a finite number within `bounds`. `unit` names the
// value in messages ("degrees", "N·m").
std::vector<CoordinateValue> parse_coordinate_values(const Model& model, const std::vector<std::string>& assignments,
                                                     const std::string& option, const std::string& unit,
                                                     const limits::Bounds& bounds, bool user_only);

// "x,y,z": three finite numbers within `bounds`.
Vec3 parse_vector(const std::string& text, const std::string& option, const limits::Bounds& bounds);

}  // namespace sinew::cli
