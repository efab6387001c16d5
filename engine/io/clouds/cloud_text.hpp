#pragma once
// Internal to the cloud readers (not installed): text as the readers see it, lines with
// their numbers, blank-separated tokens with their columns, numbers parsed as C's "C"
// locale writes them, and file text made safe to show in a message. Inline: the ascii
// readers call these once a value.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace visaccess::detail {

struct Line {
    std::string_view text;  // without the line break (\n or \r\n)
    std::size_t number = 0;
};

class LineReader {
public:
    LineReader(std::string_view bytes, std::size_t offset, std::size_t first_line)
        : bytes_(bytes), pos_(offset), next_number_(first_line) {}

    bool next(Line& line) {
        if (pos_ >= bytes_.size()) return false;
        const std::size_t end = bytes_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? bytes_.size() : end;
        std::string_view text = bytes_.substr(pos_, stop - pos_);
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        line = {text, next_number_++};
        pos_ = end == std::string_view::npos ? bytes_.size() : end + 1;
        return true;
    }
    std::size_t offset() const { return pos_; }  // the byte after the last line returned
    std::size_t next_number() const { return next_number_; }

private:
    std::string_view bytes_;
    std::size_t pos_;
    std::size_t next_number_;
};

inline bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

struct Token {
    std::string_view text;
    std::size_t column = 0;  // 1-based
};

class Tokens {
public:
    explicit Tokens(std::string_view line) : line_(line) {}
    bool next(Token& token) {
        while (pos_ < line_.size() && is_blank_char(line_[pos_])) ++pos_;
        if (pos_ >= line_.size()) return false;
        const std::size_t start = pos_;
        while (pos_ < line_.size() && !is_blank_char(line_[pos_])) ++pos_;
        token = {line_.substr(start, pos_ - start), start + 1};
        return true;
    }
    // The column just past the last character of the line (where a missing value would be).
    std::size_t end_column() const { return line_.size() + 1; }

private:
    std::string_view line_;
    std::size_t pos_ = 0;
};

inline bool is_blank(std::string_view line) {
    return std::all_of(line.begin(), line.end(), is_blank_char);
}

// Text from the file as it may appear in a message: printable, not too long.
inline std::string printable(std::string_view text) {
    constexpr std::size_t kMaxShown = 40;
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (text.size() > kMaxShown) out += "...";
    return out;
}

inline std::string shown(std::string_view text) {
    std::string out(1, '\'');  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that
    out += printable(text);
    out += '\'';
    return out;
}

// A decimal number, as C's "C" locale writes it (from_chars: no locale, no leading spaces);
// a leading '+' is accepted, as strtod would. nan and inf parse, and are left to the caller.
inline bool parse_double(std::string_view text, double& value) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

inline bool parse_unsigned(std::string_view text, std::uint64_t& value) {
    if (text.size() > 1 && text[0] == '+') text.remove_prefix(1);
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

// The value a property of `single` precision holds (a float property keeps float
// precision whichever way the file spells it). Out of float range is infinite, which the
// caller refuses: a plain cast would be undefined behaviour.
inline double as_stored(double value, bool single) {
    if (!single || !std::isfinite(value)) return value;
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
        return std::copysign(std::numeric_limits<double>::infinity(), value);
    return static_cast<double>(static_cast<float>(value));
}

}  // namespace visaccess::detail
