#pragma once
// Input and output paths as a user names them: one place that says what is wrong with a path
// (missing, a folder, unreadable, too large) and drops a UTF-8 byte-order mark, so every
// input format (model, problem, scenario, tables) treats both alike.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace sinew {

// `text` without a leading UTF-8 byte-order mark (EF BB BF), which some editors on Windows
// write; the mark carries no meaning in UTF-8 (Unicode 15, §23.8).
std::string_view without_byte_order_mark(std::string_view text);

// The whole of `path` as text (byte-order mark removed). Throws InputError naming the path and
// `field` (the option that named it, e.g. "--motion"; may be empty) when the path does not
// exist, is a folder, cannot be read, or holds more than `max_bytes`.
std::string read_text_file(const std::string& path, const std::string& field, std::size_t max_bytes = SIZE_MAX);

// Refuses an output path that is an existing folder, or whose folder does not exist or is not
// a folder, naming `field`.
void check_output_file(const std::string& path, const std::string& field);

// Refuses an output folder path that exists as something other than a folder.
void check_output_folder(const std::string& path, const std::string& field);

}  // namespace sinew
