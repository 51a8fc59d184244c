// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A cursor over a text buffer for the ASCII readers: tokens, numbers through
// std::from_chars (no iostreams, no locale), line numbers for error messages.
// Private to modules/io.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "bde/core/error.h"
#include "bde/core/progress.h"

namespace bde::io::detail {

class TextScanner {
  public:
    /// `file` names the buffer in error messages; `firstLine` is the line number of text[0].
    TextScanner(std::string_view text, std::string file, long firstLine = 1)
        : begin_(text.data()),
          p_(text.data()),
          end_(text.data() + text.size()),
          line_(firstLine),
          file_(std::move(file)) {}

    /// Reports the offset reached to `meter` at every line (not owned; null: none).
    void reportTo(ProgressMeter* meter) { meter_ = meter; }

    long line() const { return line_; }
    const std::string& file() const { return file_; }
    std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }
    bool atEnd() const { return p_ == end_; }
    std::string_view remaining() const { return {p_, static_cast<std::size_t>(end_ - p_)}; }

    /// Skips spaces, tabs and carriage returns, not newlines.
    void skipBlanks() {
        while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
    }
    /// True when only blanks remain on the current line.
    bool atLineEnd() {
        skipBlanks();
        return p_ == end_ || *p_ == '\n';
    }
    /// Consumes the rest of the line, which must be blank; else throws naming `context`.
    void expectLineEnd(const std::string& context) {
        if (!atLineEnd())
            fail(context, "expected end of line, found '" + std::string(peekToken()) + "'");
        nextLine();
    }
    /// Moves past the next newline (or to the end).
    void nextLine() {
        while (p_ != end_ && *p_ != '\n') ++p_;
        if (p_ != end_) {
            ++p_;
            ++line_;
        }
        if (meter_) meter_->reached(offset());
    }
    /// Skips lines that are empty or whose first non-blank character is '#'.
    void skipEmptyAndCommentLines() {
        for (;;) {
            skipBlanks();
            if (p_ == end_) return;
            if (*p_ == '\n' || *p_ == '#') {
                nextLine();
                continue;
            }
            return;
        }
    }
    /// The rest of the current line without its newline; moves to the next line.
    std::string_view restOfLine() {
        skipBlanks();
        const char* start = p_;
        while (p_ != end_ && *p_ != '\n') ++p_;
        std::string_view rest(start, static_cast<std::size_t>(p_ - start));
        while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) rest.remove_suffix(1);
        nextLine();
        return rest;
    }
    /// The next token on this line without consuming it ("" at line end).
    std::string_view peekToken() {
        skipBlanks();
        const char* q = p_;
        while (q != end_ && !isDelimiter(*q)) ++q;
        return {p_, static_cast<std::size_t>(q - p_)};
    }
    /// The next token on this line ("" at line end).
    std::string_view token() {
        std::string_view t = peekToken();
        p_ += t.size();
        return t;
    }

    /// Reads a number of type T (float, double or an integer type) from this line. Returns
    /// false, consuming nothing, when the next token is not exactly one such number.
    template <typename T>
    bool tryNumber(T& value) {
        skipBlanks();
        outOfFloatRange_ = false;
        const char* start = p_;
        if (start != end_ && *start == '+') ++start;  // from_chars rejects a leading '+'
        auto [ptr, ec] = std::from_chars(start, end_, value);
        if constexpr (std::is_floating_point_v<T>) {
            // Beyond T's range from_chars gives up; read the text as long double and
            // take an underflow (1e-50) as its rounding (0 or a subnormal), refusing an
            // overflow (1e39 for float) with its own message (see failExpected).
            if (ec == std::errc::result_out_of_range) {
                long double wide;
                auto [pw, ew] = std::from_chars(start, end_, wide);
                if (ew != std::errc() || pw != ptr) return false;
                if (std::abs(wide) > std::numeric_limits<T>::max()) {
                    outOfFloatRange_ = true;
                    return false;
                }
                value = static_cast<T>(wide);
                ec = std::errc();
            }
        }
        if (ec != std::errc() || (ptr != end_ && !isDelimiter(*ptr))) return false;
        p_ = ptr;
        return true;
    }
    /// A number that must be finite (a material or transform value, not a coordinate, for
    /// which NaN marks an invalid point).
    template <typename T>
    T finiteNumber(const std::string& field) {
        const char* saved = p_;
        const T value = number<T>(field);
        if (!std::isfinite(value)) {
            p_ = saved;
            failExpected(field, "a finite number");
        }
        return value;
    }
    /// Reads one number both as float and as double (the same text, each rounded once).
    bool tryFloatAndDouble(float& f, double& d) {
        skipBlanks();
        const char* start = p_;
        if (start != end_ && *start == '+') ++start;
        outOfFloatRange_ = false;
        auto [pd, ed] = std::from_chars(start, end_, d);
        if (ed != std::errc() || (pd != end_ && !isDelimiter(*pd))) return false;
        auto [pf, ef] = std::from_chars(start, end_, f);
        if (ef == std::errc::result_out_of_range) {
            // As tryNumber: an underflow is its rounding, an overflow refused.
            if (std::abs(d) > std::numeric_limits<float>::max()) {
                outOfFloatRange_ = true;
                return false;
            }
            f = static_cast<float>(d);
            pf = pd;
        } else if (ef != std::errc() || pf != pd) {
            return false;
        }
        p_ = pf;
        return true;
    }
    /// Like tryNumber, but also false (consuming nothing) when the value is outside
    /// [lo, hi].
    template <typename T>
    bool tryNumberIn(T& value, T lo, T hi) {
        const char* saved = p_;
        if (tryNumber(value) && value >= lo && value <= hi) return true;
        p_ = saved;
        return false;
    }
    /// Reads a number or throws "expected <what>, found '<token>'" naming `field`.
    template <typename T>
    T number(const std::string& field, const char* what = "a number") {
        T value{};
        if (!tryNumber(value)) failExpected(field, what);
        return value;
    }
    /// Throws an InputError for the current line: "<file>: line <n>: <field>: <what>".
    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw InputError(ErrorLocation{file_, line_, -1, field}, what);
    }
    /// Throws "expected <what>, found '<next token>'" (or "found end of line").
    [[noreturn]] void failExpected(const std::string& field, std::string what) {
        std::string_view t = peekToken();
        if (t.empty())
            fail(field,
                 "expected " + what + ", found " + (p_ == end_ ? "end of file" : "end of line"));
        if (outOfFloatRange_) what = "a number within float range (magnitude up to 3.4e38)";
        constexpr std::size_t kShown = 40;
        std::string shown(t.substr(0, kShown));
        for (char& c : shown)
            if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
        fail(field, "expected " + what + ", found '" + shown + (t.size() > kShown ? "...'" : "'"));
    }

  private:
    bool outOfFloatRange_ = false;  // the last tryNumber met a value beyond float
    static bool isDelimiter(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

    const char* begin_;
    const char* p_;
    const char* end_;
    long line_;
    std::string file_;
    ProgressMeter* meter_ = nullptr;
};

}  // namespace bde::io::detail
