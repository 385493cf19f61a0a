// Text that toml++ 3.3.0 must not be given (toml_guard.hpp). A small scanner that knows only
// where TOML's strings and comments begin and end; everything else is toml++'s to judge.
#include "toml_guard.hpp"

#include "value_text.hpp"

namespace granhydro::config {
namespace {

bool is_continuation(char ch) { return (static_cast<unsigned char>(ch) & 0xC0u) == 0x80u; }
bool is_ascii(char ch) { return static_cast<unsigned char>(ch) < 0x80u; }

class Scanner {
 public:
  Scanner(std::string_view text, const SourceText& lines, const std::string& name)
      : text_(text), lines_(lines), name_(name) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") p_ = 3;  // toml++ skips the byte order mark too
  }

  void run() {
    while (p_ < text_.size()) {
      const char ch = text_[p_];
      if (ch == '#') {
        skip_to_line_end();
      } else if ((ch == '"' || ch == '\'') && string_may_start()) {
        string(ch);
        last_ = ch;
      } else if (!is_ascii(ch)) {
        refuse("non-ASCII character '" + character() +
               "' outside a string or comment (TOML allows such characters only in strings and comments)");
      } else {
        if (ch == '\n') {
          last_ = '\n';
        } else if (ch != ' ' && ch != '\t' && ch != '\r') {
          last_ = ch;
        }
        step();
      }
    }
  }

 private:
  // One byte forward, keeping the line and the column (in code points) of text_[p_].
  void step() {
    if (text_[p_] == '\n') {
      ++line_;
      column_ = 1;
    } else if (!is_continuation(text_[p_])) {
      ++column_;
    }
    ++p_;
    while (p_ < text_.size() && is_continuation(text_[p_])) ++p_;
  }
  bool at(std::string_view s) const { return text_.substr(p_, s.size()) == s; }
  // A quote opens a string only where TOML has a key or a value: at a line's start, after '=',
  // '.', or in an array or inline table. Elsewhere (nx = 64"x") toml++ reads it as part of a bare
  // value, up to the next space, ']', '}', ',' or '#'.
  bool string_may_start() const { return std::string_view("\n=.[{,").find(last_) != std::string_view::npos; }
  void skip_to_line_end() {
    while (p_ < text_.size() && text_[p_] != '\n') step();
  }
  std::string character() const {
    std::size_t n = 1;
    while (p_ + n < text_.size() && is_continuation(text_[p_ + n])) ++n;
    return std::string(text_.substr(p_, n));
  }
  [[noreturn]] void refuse(const std::string& why) const {
    fail(name_ + ":" + std::to_string(line_) + ":" + std::to_string(column_),
         why + "; the line reads '" + one_line(lines_.line(line_), 60) + "'");
  }

  // A string from its opening quote: basic "..." or literal '...', single or triple. An unclosed
  // single-line string ends at its line's end; toml++ reports it.
  void string(char quote) {
    const std::string triple(3, quote);
    const bool multi_line = at(triple);
    for (int i = 0; i < (multi_line ? 3 : 1); ++i) step();
    while (p_ < text_.size()) {
      const char ch = text_[p_];
      if (!multi_line && ch == '\n') return;
      if (multi_line && at(triple)) {
        // Up to two quotes may end the content just before the closing three: """a""""" is 'a""'.
        for (int i = 0; i < 5 && p_ < text_.size() && text_[p_] == quote; ++i) step();
        return;
      }
      if (ch == quote && !multi_line) {
        step();
        return;
      }
      if (ch == '\\' && quote == '"') {
        step();
        if (multi_line) after_backslash();
        if (p_ < text_.size() && text_[p_] != '\n') step();  // the escaped character
        continue;
      }
      step();
    }
  }

  // In a multi-line basic string toml++ tests the character after a backslash, and after a
  // line-ending backslash every character up to the next line's first, for whitespace.
  void after_backslash() {
    std::size_t q = p_;
    while (q < text_.size() && (text_[q] == ' ' || text_[q] == '\t' || text_[q] == '\r' || text_[q] == '\n')) ++q;
    if (q < text_.size() && !is_ascii(text_[q])) {
      while (p_ < q) step();
      refuse("non-ASCII character '" + character() +
             "' right after a backslash in a multi-line string, which toml++ 3.3 cannot read safely; write it "
             "as an escape (\\u....) or put an ASCII character before it");
    }
  }

  std::string_view text_;
  const SourceText& lines_;
  const std::string& name_;
  std::size_t p_ = 0;
  int line_ = 1, column_ = 1;
  char last_ = '\n';  // the last character on this line that is not a space; '\n' at its start
};

}  // namespace

void check_non_ascii_placement(std::string_view text, const SourceText& lines, const std::string& name) {
  Scanner(text, lines, name).run();
}

}  // namespace granhydro::config
