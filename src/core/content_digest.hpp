// A digest of what a file or a vessel folder holds, so that a result built from inputs (a
// response table) can later tell whether it is being used with the same inputs
// (docs/response_table.md, "Files"). FNV-1a, 64 bits (Fowler, Noll and Vo): an identity check
// against mistakes, not a defence against forgery.
#pragma once

#include <string>
#include <string_view>

namespace workability {

/// 16 hex digits of the FNV-1a 64-bit hash of `bytes`.
[[nodiscard]] std::string fnv1a_hex(std::string_view bytes);

/// The digest of a regular file's bytes, or of a folder: every regular file below it, in
/// sorted order of their relative paths, each as its path, a NUL and its bytes. InputError
/// naming `path` when it is neither or cannot be read; files beyond max_input_file_bytes are
/// refused as every reader refuses them.
[[nodiscard]] std::string content_digest(const std::string& path);

}  // namespace workability
