#include "plot/svg_writer.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace workability::plot {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids control characters other than tab, newline and carriage return, even
        // as references; a parser would reject the whole chart.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += ' ';
        else
          out += c;
    }
  }
  return out;
}

std::string format_number(double value) {
  if (!std::isfinite(value)) throw std::logic_error("format_number: a NaN or infinite coordinate");
  std::string s = fmt::format("{:.2f}", value);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

Attribute attr(std::string name, std::string value) { return {std::move(name), std::move(value)}; }
Attribute attr(std::string name, const char* value) { return {std::move(name), std::string(value)}; }
Attribute attr(std::string name, double value) { return {std::move(name), format_number(value)}; }

void SvgWriter::start_tag(const std::string& name, const Attributes& attributes) {
  out_ += '<';
  out_ += name;
  for (const auto& a : attributes) {
    out_ += ' ';
    out_ += a.name;
    out_ += "=\"";
    out_ += xml_escape(a.value);
    out_ += '"';
  }
}

void SvgWriter::open(const std::string& name, const Attributes& attributes) {
  start_tag(name, attributes);
  out_ += ">\n";
  open_.push_back(name);
}

void SvgWriter::close() {
  if (open_.empty()) throw std::logic_error("SvgWriter::close: no open element");
  out_ += "</" + open_.back() + ">\n";
  open_.pop_back();
}

void SvgWriter::empty(const std::string& name, const Attributes& attributes) {
  start_tag(name, attributes);
  out_ += "/>\n";
}

void SvgWriter::text(const std::string& name, const Attributes& attributes, const std::string& content) {
  start_tag(name, attributes);
  out_ += '>';
  out_ += xml_escape(content);
  out_ += "</" + name + ">\n";
}

std::string SvgWriter::str() const {
  if (!open_.empty()) throw std::logic_error("SvgWriter::str: <" + open_.back() + "> is still open");
  return out_;
}

void PathData::point(char command, double x, double y) {
  d_ += command;
  d_ += format_number(x);
  d_ += ' ';
  d_ += format_number(y);
}

void PathData::move_to(double x, double y) { point('M', x, y); }
void PathData::line_to(double x, double y) { point('L', x, y); }

}  // namespace workability::plot
