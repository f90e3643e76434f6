// ExactWriter / ExactReader: numbers as text that reads back bit for bit (C99 hex floats,
// "%a"), for checkpoints: a resumed run must continue from exactly the saved state.
// Values are separated by spaces; a reader throws std::runtime_error on a malformed token.
// Header-only: both the Bullet layer (src/sim) and the core use it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace packsim {

class ExactWriter {
 public:
  ExactWriter& real(double v);
  ExactWriter& integer(std::int64_t v);
  ExactWriter& word(const std::string& w);  // no spaces
  ExactWriter& newline();
  // The text, moved out (call once, at the end): a checkpoint's world section is ~15 MB at
  // 15 000 bodies, and a copy of it showed in the run's peak memory.
  std::string str() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads in place: the text must outlive the reader (a checkpoint of 15 000 bodies is ~15 MB,
// and a copy per reader showed in the run's peak memory).
class ExactReader {
 public:
  explicit ExactReader(std::string_view text) : text_(text) {}
  double real();
  std::int64_t integer();
  std::string word();
  // Reads a word and throws unless it is `expected` (section tags keep files self-checking).
  void expect(const std::string& expected);

 private:
  std::string_view text_;
  size_t at_ = 0;
};

// Definitions.


inline ExactWriter& ExactWriter::real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a ", v);
  out_ += buf;
  return *this;
}

inline ExactWriter& ExactWriter::integer(std::int64_t v) {
  out_ += std::to_string(v);
  out_ += ' ';
  return *this;
}

inline ExactWriter& ExactWriter::word(const std::string& w) {
  out_ += w;
  out_ += ' ';
  return *this;
}

inline ExactWriter& ExactWriter::newline() {
  out_ += '\n';
  return *this;
}

inline std::string ExactReader::word() {
  auto blank = [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; };
  while (at_ < text_.size() && blank(text_[at_])) ++at_;
  if (at_ == text_.size()) throw std::runtime_error("checkpoint ends early");
  const size_t start = at_;
  while (at_ < text_.size() && !blank(text_[at_])) ++at_;
  return std::string(text_.substr(start, at_ - start));
}

inline double ExactReader::real() {
  const std::string w = word();
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (end != w.c_str() + w.size()) throw std::runtime_error("checkpoint: '" + w + "' is not a number");
  return v;
}

inline std::int64_t ExactReader::integer() {
  const std::string w = word();
  char* end = nullptr;
  const long long v = std::strtoll(w.c_str(), &end, 10);
  if (end != w.c_str() + w.size()) throw std::runtime_error("checkpoint: '" + w + "' is not an integer");
  return v;
}

inline void ExactReader::expect(const std::string& expected) {
  const std::string w = word();
  if (w != expected) throw std::runtime_error("checkpoint: expected '" + expected + "', found '" + w + "'");
}

}  // namespace packsim
