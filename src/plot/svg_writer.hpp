// Building SVG text: elements and attributes, escaping, number formatting. The writer keeps
// the open elements so that what it returns is always balanced.
#pragma once

#include <string>
#include <vector>

namespace workability::plot {

[[nodiscard]] std::string xml_escape(const std::string& text);

/// A coordinate or length as SVG text: at most 2 decimals, no trailing zeros, no "-0".
/// Throws std::logic_error for NaN or infinity: no such number is ever written.
[[nodiscard]] std::string format_number(double value);

struct Attribute {
  std::string name;
  std::string value;  // unescaped; the writer escapes it
};
[[nodiscard]] Attribute attr(std::string name, std::string value);
[[nodiscard]] Attribute attr(std::string name, const char* value);
[[nodiscard]] Attribute attr(std::string name, double value);

using Attributes = std::vector<Attribute>;

class SvgWriter {
 public:
  void open(const std::string& name, const Attributes& attributes = {});
  void close();
  /// An element without content: <name .../>.
  void empty(const std::string& name, const Attributes& attributes);
  /// An element holding escaped text, e.g. <text>, <title>.
  void text(const std::string& name, const Attributes& attributes, const std::string& content);
  /// The text so far; throws std::logic_error while elements are open.
  [[nodiscard]] std::string str() const;

 private:
  void start_tag(const std::string& name, const Attributes& attributes);
  std::string out_;
  std::vector<std::string> open_;
};

/// SVG path data ("M1 2L3 4"), coordinates formatted by format_number.
class PathData {
 public:
  void move_to(double x, double y);
  void line_to(double x, double y);
  [[nodiscard]] bool empty() const { return d_.empty(); }
  [[nodiscard]] const std::string& str() const { return d_; }

 private:
  void point(char command, double x, double y);
  std::string d_;
};

}  // namespace workability::plot
