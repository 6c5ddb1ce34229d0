// What every fuzz target shares: a private temporary folder per process, writing the fuzz input
// (or parts of it) into files there, and the readers' contract.
//
// The contract: a reader given any bytes either returns a value or throws InputError. Anything
// else is a finding: a sanitizer report, a crash, a hang or a blown memory limit (libFuzzer
// catches those), and any other exception, which would reach the user as an internal fault
// (exit status 3) instead of a message naming the file. The other exceptions are turned into
// abort() here so that libFuzzer records the input as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <unistd.h>

#include "core/error.hpp"

namespace workability::fuzz {

/// A folder of this process's own under $TMPDIR (or /tmp), removed when the process exits
/// normally; a crashing run leaves it behind, which is harmless and shows what was read.
inline const std::filesystem::path& temp_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/workability-fuzz-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!mkdtemp(buffer.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::filesystem::path p(buffer.data());
    static const std::filesystem::path removed_at_exit = p;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(removed_at_exit, ec);
    });
    return p;
  }();
  return dir;
}

/// A sub-folder of temp_dir() (created once), for readers that take a folder.
inline std::filesystem::path sub_dir(const std::string& name) {
  const auto p = temp_dir() / name;
  std::filesystem::create_directories(p);
  return p;
}

inline void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz: cannot read %s\n", path.c_str());
    std::abort();
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

/// The separator of multi-file inputs: a line "====" between the files' texts (so that a seed
/// stays readable text and a mutation of one file rarely moves bytes into another).
inline constexpr std::string_view part_separator = "\n====\n";

/// Splits a multi-file input into at most `count` parts; missing parts are empty, anything
/// after the last separator stays in the last part.
inline std::vector<std::string_view> split_parts(std::string_view text, std::size_t count) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < count) {
    const auto at = text.find(part_separator);
    if (at == std::string_view::npos) break;
    parts.push_back(text.substr(0, at));
    text.remove_prefix(at + part_separator.size());
  }
  parts.push_back(text);
  parts.resize(count);
  return parts;
}

/// The source tree (fixed companion files such as climates/northsea-marin1986 come from it).
inline std::filesystem::path source_dir() { return WORKABILITY_SOURCE_DIR; }

/// Runs one reader call under the contract.
template <class F>
void expect_value_or_input_error(F&& read) {
  try {
    read();
  } catch (const InputError&) {
    // The reader refused the input with a message naming the file: the contract holds.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nfuzz: FINDING: an exception other than InputError escaped the reader: %s: %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace workability::fuzz
