// The one error type for bad input (files, fields, options).
// It carries where the problem is (file, and a line, row or field inside it) and what was
// expected; `main` prints what() as one line and exits with status 2 (docs/architecture.md,
// "Errors"). Numerical outcomes such as "did not converge" are not errors: they are
// reported as a Termination value by the stage that computes them.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace workability {

class InputError : public std::runtime_error {
 public:
  /// file: the path as the user gave it (or an option name such as "--job-hours");
  /// where: "line 12", "row 7", "field transition_matrix.time_step_h" or "" when not known;
  /// problem: what is wrong and, where possible, what was expected.
  InputError(std::string file, std::string where, std::string problem);

  const std::string& file() const noexcept { return file_; }
  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  std::string where_;
  std::string problem_;
};

/// The one way option and field validation reaches the user: throws InputError(file, where,
/// the first problem) when `problems` (the messages of a validate() function, which name the
/// field, its value and the rule) is not empty. `file` is the user's file or option.
void throw_if_invalid(const std::vector<std::string>& problems, const std::string& file, const std::string& where = "");

}  // namespace workability
