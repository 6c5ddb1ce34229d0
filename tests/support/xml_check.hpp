// A small XML well-formedness checker for tests of generated SVG and HTML (no validation
// against a schema): enough to catch what breaks a browser's or an XML parser's reading.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace workability::test {

/// The first well-formedness problem of text as "line N: what", or nullopt: one root element,
/// tags balanced and properly nested, attributes quoted and not repeated, only the five
/// predefined entities and numeric character references, no '<' or bare '&' in text or
/// attribute values. Comments, processing instructions (<?xml ...?>), CDATA sections and a
/// <!DOCTYPE ...> before the root are tolerated.
[[nodiscard]] std::optional<std::string> xml_error(const std::string& text);

/// The number of start tags (and empty-element tags) named `name`, e.g. "circle".
[[nodiscard]] std::size_t count_elements(const std::string& text, const std::string& name);

}  // namespace workability::test
