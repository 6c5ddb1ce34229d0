#include "core/content_digest.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace workability {

namespace {
constexpr std::uint64_t fnv_offset = 14695981039346656037ull, fnv_prime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= fnv_prime;
  }
  return h;
}
}  // namespace

std::string fnv1a_hex(std::string_view bytes) { return fmt::format("{:016x}", fnv1a(fnv_offset, bytes)); }

std::string content_digest(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return fnv1a_hex(read_text_file(path));
  if (!fs::is_directory(path, ec)) throw InputError(path, "", "neither a file nor a folder: nothing to identify");
  std::vector<fs::path> files;
  for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) files.push_back(fs::relative(it->path(), path, ec));
  if (ec) throw InputError(path, "", "cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  std::uint64_t h = fnv_offset;
  for (const auto& f : files) {
    h = fnv1a(h, f.generic_string());
    h = fnv1a(h, std::string_view("\0", 1));
    h = fnv1a(h, read_text_file((fs::path(path) / f).string()));
  }
  return fmt::format("{:016x}", h);
}

}  // namespace workability
