// Every input file is read through here, so that the checks every reader needs are made once:
// a folder or a missing file is named as such, an oversized file is refused before it is read,
// and a UTF-8 byte-order mark (as spreadsheet programs write) is dropped (docs/architecture.md,
// "Errors"; docs/formats/limits.md).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace workability {

/// The largest input file read: 1 GiB (an hourly series of 100 years is about 50 MiB).
inline constexpr std::uintmax_t max_input_file_bytes = std::uintmax_t{1} << 30;

/// Throws InputError(path, "", ...) unless `path` is an existing regular file (or a link to
/// one) no larger than max_input_file_bytes. `expected` says what should be there ("a CSV file").
void require_input_file(const std::string& path, std::string_view expected = "a file");

/// The whole file as text, without a leading UTF-8 byte-order mark; checks as above.
[[nodiscard]] std::string read_text_file(const std::string& path, std::string_view expected = "a file");

/// `text` without a leading UTF-8 byte-order mark.
[[nodiscard]] std::string_view without_byte_order_mark(std::string_view text);

}  // namespace workability
