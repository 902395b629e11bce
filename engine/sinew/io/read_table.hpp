#pragma once
// Readers for OpenSim .mot/.sto and CSV tables. Every problem is an InputError naming the
// file, the line and the column: malformed or missing numbers, rows of the wrong length,
// NaN or infinite values, time not strictly increasing, header counts that disagree.
#include <string>

#include "sinew/io/table.hpp"

namespace sinew {

// Reads `path`, choosing the format by its extension (table_format_for_path); `field` names
// the option that gave the path (e.g. "--motion") in messages.
Table read_table(const std::string& path, const std::string& field = "");

// Parses table text (a leading UTF-8 byte-order mark is dropped); `source` names it in messages.
Table parse_table(const std::string& text, const std::string& source, TableFormat format);

}  // namespace sinew
