#include "core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability {

void require_input_file(const std::string& path, std::string_view expected) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found || (ec && !fs::exists(status)))
    throw InputError(path, "", fmt::format("no such file (expected {} here)", expected));
  if (fs::is_directory(status)) throw InputError(path, "", fmt::format("is a folder, expected {}", expected));
  if (!fs::is_regular_file(status))
    throw InputError(path, "", fmt::format("is not a regular file, expected {}", expected));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read the file's size: " + ec.message());
  if (size > max_input_file_bytes)
    throw InputError(path, "", fmt::format("is {:.1f} MiB, more than the {} MiB an input file may have", 
                                           static_cast<double>(size) / 1048576.0, max_input_file_bytes >> 20));
}

std::string_view without_byte_order_mark(std::string_view text) {
  constexpr std::string_view bom = "\xEF\xBB\xBF";
  return text.substr(0, bom.size()) == bom ? text.substr(bom.size()) : text;
}

std::string read_text_file(const std::string& path, std::string_view expected) {
  require_input_file(path, expected);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file (unreadable)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  std::string text = std::move(buffer).str();
  if (without_byte_order_mark(text).size() != text.size()) text.erase(0, 3);
  return text;
}

}  // namespace workability
