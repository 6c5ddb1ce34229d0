// Reads a criteria set (criteria/*.toml; docs/formats/criteria.md).
#pragma once

#include <string>

#include "workability/criteria.hpp"

namespace workability::operability {

[[nodiscard]] CriteriaSet read_criteria(const std::string& path);
[[nodiscard]] CriteriaSet parse_criteria(const std::string& text, const std::string& path);

}  // namespace workability::operability
