#include "scenario/diagnostics.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "io/printable_text.h"

namespace packsim {

std::string Diagnostic::text() const {
  if (names_key || key.empty()) return message;
  // Tolerate a message that already starts with its key ("feed.height must be ..."),
  // so it is not printed twice.
  if (message.compare(0, key.size() + 1, key + " ") == 0) return message;
  return key + " " + message;
}

void Diagnostics::error(SourceLoc where, std::string key, std::string message) {
  errors_.push_back(Diagnostic{std::move(where), std::move(key), std::move(message), false});
}

void Diagnostics::error_sentence(SourceLoc where, std::string key, std::string sentence) {
  errors_.push_back(Diagnostic{std::move(where), std::move(key), std::move(sentence), true});
}

void Diagnostics::append(const Diagnostics& other) {
  errors_.insert(errors_.end(), other.errors_.begin(), other.errors_.end());
}

void Diagnostics::sort_by_location() {
  auto rank = [](const Diagnostic& d) {
    const int group = d.where.file == "--set" ? 2 : d.where.line > 0 ? 0 : 1;
    return std::make_tuple(group, d.where.line, d.where.column);
  };
  std::stable_sort(errors_.begin(), errors_.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return rank(a) < rank(b); });
}

namespace {

constexpr std::size_t kMaxErrorsShown = 50;       // a file of 10^5 typos is not printed whole
constexpr std::size_t kMaxMessageChars = 400;     // a message quoting a long value is cut
constexpr std::size_t kMaxSourceLineChars = 200;  // a longer source line is not shown

// "file:line:col: ", "file: ", "--set KEY=VALUE: " or "" for an error with no place.
std::string location_prefix(const SourceLoc& w) {
  if (w.file == "--set") return "--set " + w.text + ": ";
  if (w.file.empty()) return "";
  if (w.line <= 0) return w.file + ": ";
  std::string s = w.file + ":" + std::to_string(w.line);
  if (w.column > 0) s += ":" + std::to_string(w.column);
  return s + ": ";
}

// The source line indented by three spaces and a caret under `column`. Columns count
// code points (as toml++ does), and tabs are copied so the caret lines up in a terminal.
std::string caret_block(const SourceLoc& w) {
  const std::string indent = "   ";
  std::string out = indent + w.text + "\n" + indent;
  int col = 1;
  for (std::size_t i = 0; i < w.text.size() && col < w.column; ++i) {
    const unsigned char c = static_cast<unsigned char>(w.text[i]);
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte: same code point
    out += c == '\t' ? '\t' : ' ';
    ++col;
  }
  for (; col < w.column; ++col) out += ' ';
  return out + "^\n";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Two-row Levenshtein: insertions, deletions and substitutions all cost 1.
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitute});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string Diagnostics::render() const {
  std::string out;
  std::size_t shown = 0;
  for (const Diagnostic& d : errors_) {
    if (shown++ == kMaxErrorsShown) {
      out += "... and " + std::to_string(errors_.size() - kMaxErrorsShown) + " more errors\n";
      break;
    }
    // What came from the user's file is quoted printably: a NUL or a terminal escape in a
    // scenario must not reach the terminal, and a line of a megabyte is not shown whole.
    out += printable(location_prefix(d.where) + "error: " + d.text(), kMaxMessageChars) + "\n";
    const bool in_file = d.where.file != "--set" && d.where.line > 0 && !d.where.text.empty();
    const bool caret_fits = d.where.column > 0 && d.where.text.size() <= kMaxSourceLineChars;
    if (in_file && caret_fits && printable(d.where.text, kMaxSourceLineChars) == d.where.text) out += caret_block(d.where);
  }
  return out;
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {  // strict: ties keep the earlier candidate
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace packsim
