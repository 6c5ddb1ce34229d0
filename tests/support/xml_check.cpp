#include "xml_check.hpp"

#include <cctype>
#include <set>
#include <vector>

namespace workability::test {
namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
bool name_char(char c) {
  return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// A recursive-descent reader that stops at the first problem (thrown as Problem).
struct Problem {
  std::size_t at;
  std::string what;
};

class Reader {
 public:
  explicit Reader(const std::string& text) : t_(text) {}

  void document() {
    prolog();
    if (at_end()) fail("no root element");
    if (t_[i_] != '<') fail("text before the root element");
    element();
    misc();
    if (!at_end()) fail("content after the root element");
  }

  [[nodiscard]] std::size_t line_of(std::size_t at) const {
    std::size_t line = 1;
    for (std::size_t k = 0; k < at && k < t_.size(); ++k) line += t_[k] == '\n' ? 1 : 0;
    return line;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Problem{i_, what}; }
  [[noreturn]] void fail_at(std::size_t at, const std::string& what) const { throw Problem{at, what}; }
  [[nodiscard]] bool at_end() const { return i_ >= t_.size(); }
  [[nodiscard]] bool starts(const char* s) const { return t_.compare(i_, std::char_traits<char>::length(s), s) == 0; }
  void skip_space() {
    while (!at_end() && space(t_[i_])) ++i_;
  }

  void skip_past(const char* end, const char* what) {
    const auto k = t_.find(end, i_);
    if (k == std::string::npos) fail(std::string("unterminated ") + what);
    i_ = k + std::char_traits<char>::length(end);
  }

  // Comments, processing instructions and whitespace, which may stand around the root.
  bool skip_misc_one() {
    skip_space();
    if (starts("<!--")) {
      skip_past("-->", "comment");
      return true;
    }
    if (starts("<?")) {
      skip_past("?>", "processing instruction");
      return true;
    }
    return false;
  }
  void misc() {
    while (skip_misc_one()) {
    }
  }
  void prolog() {
    misc();
    if (starts("<!DOCTYPE") || starts("<!doctype")) {
      skip_past(">", "<!DOCTYPE");
      misc();
    }
  }

  std::string name() {
    if (at_end() || !name_start(t_[i_])) fail("a name expected");
    const std::size_t from = i_;
    while (!at_end() && name_char(t_[i_])) ++i_;
    return t_.substr(from, i_ - from);
  }

  // &amp; &lt; &gt; &quot; &apos; &#123; &#x1F;
  void reference() {
    const std::size_t from = i_;
    const auto semi = t_.find(';', i_);
    if (semi == std::string::npos || semi - i_ > 12) fail_at(from, "bare '&' (not an entity reference)");
    const std::string body = t_.substr(i_ + 1, semi - i_ - 1);
    static const std::set<std::string> predefined = {"amp", "lt", "gt", "quot", "apos"};
    bool ok = predefined.count(body) > 0;
    if (!ok && body.size() > 1 && body[0] == '#') {
      const bool hex = body[1] == 'x';
      const std::string digits = body.substr(hex ? 2 : 1);
      ok = !digits.empty();
      for (const char c : digits)
        ok = ok && (hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c)));
    }
    if (!ok) fail_at(from, "unknown entity &" + body + ";");
    i_ = semi + 1;
  }

  void attribute_value() {
    if (at_end() || (t_[i_] != '"' && t_[i_] != '\'')) fail("attribute value not quoted");
    const char quote = t_[i_++];
    while (!at_end() && t_[i_] != quote) {
      if (t_[i_] == '<') fail("'<' in an attribute value");
      if (t_[i_] == '&')
        reference();
      else
        ++i_;
    }
    if (at_end()) fail("unterminated attribute value");
    ++i_;
  }

  // After the element's name: attributes up to '>' or '/>'; true if the element is empty.
  bool attributes() {
    std::set<std::string> seen;
    for (;;) {
      const bool had_space = !at_end() && space(t_[i_]);
      skip_space();
      if (at_end()) fail("unterminated start tag");
      if (t_[i_] == '>') {
        ++i_;
        return false;
      }
      if (starts("/>")) {
        i_ += 2;
        return true;
      }
      if (!had_space) fail("attributes must be separated by whitespace");
      const std::size_t from = i_;
      const std::string n = name();
      if (!seen.insert(n).second) fail_at(from, "attribute " + n + " repeated");
      skip_space();
      if (at_end() || t_[i_] != '=') fail("'=' expected after attribute " + n);
      ++i_;
      skip_space();
      attribute_value();
    }
  }

  void element() {
    struct Open {
      std::string name;
      std::size_t at;
    };
    std::vector<Open> open;
    do {
      if (at_end()) fail_at(open.back().at, "<" + open.back().name + "> is not closed");
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<![CDATA[")) {
        skip_past("]]>", "CDATA section");
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts("</")) {
        const std::size_t from = i_;
        i_ += 2;
        const std::string n = name();
        skip_space();
        if (at_end() || t_[i_] != '>') fail("'>' expected in end tag </" + n + ">");
        ++i_;
        if (open.empty() || open.back().name != n)
          fail_at(from, "</" + n + "> does not close " + (open.empty() ? std::string("anything") : "<" + open.back().name + ">"));
        open.pop_back();
      } else if (t_[i_] == '<') {
        const std::size_t from = i_;
        ++i_;
        if (at_end() || !name_start(t_[i_])) fail_at(from, "'<' in text");
        const std::string n = name();
        if (!attributes()) open.push_back({n, from});
      } else if (t_[i_] == '&') {
        reference();
      } else {
        ++i_;
      }
    } while (!open.empty());
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace

std::optional<std::string> xml_error(const std::string& text) {
  Reader r(text);
  try {
    r.document();
  } catch (const Problem& p) {
    return "line " + std::to_string(r.line_of(p.at)) + ": " + p.what;
  }
  return std::nullopt;
}

std::size_t count_elements(const std::string& text, const std::string& name) {
  std::size_t n = 0;
  const std::string open = "<" + name;
  for (auto k = text.find(open); k != std::string::npos; k = text.find(open, k + 1)) {
    const std::size_t after = k + open.size();
    if (after < text.size() && (space(text[after]) || text[after] == '>' || text[after] == '/')) ++n;
  }
  return n;
}

}  // namespace workability::test
