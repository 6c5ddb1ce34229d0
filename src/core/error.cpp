#include "core/error.hpp"

#include <utility>

namespace workability {
namespace {
std::string compose(const std::string& file, const std::string& where, const std::string& problem) {
  std::string message = file;
  if (!where.empty()) message += ": " + where;
  message += ": " + problem;
  // One line, always: a problem text must never break the single-line contract.
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}
}  // namespace

InputError::InputError(std::string file, std::string where, std::string problem)
    : std::runtime_error(compose(file, where, problem)),
      file_(std::move(file)),
      where_(std::move(where)),
      problem_(std::move(problem)) {}

void throw_if_invalid(const std::vector<std::string>& problems, const std::string& file, const std::string& where) {
  if (!problems.empty()) throw InputError(file, where, problems.front());
}

}  // namespace workability
