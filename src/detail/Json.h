// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Json.h
/// The one JSON writer of Kinosteer's tools (kinosteer_analyze's --json output, the
/// benchmark's and kinosteer_report's summary.json): a small streaming writer, no dependency.
///
/// - Strings (keys and values) are escaped per RFC 8259: `"` and `\` with a backslash,
///   \b \f \n \r \t by name, every other control character below U+0020 as \u00XX. Valid
///   UTF-8 passes through unchanged; a byte that is not part of a valid UTF-8 sequence is
///   written as U+FFFD (the replacement character), so the output is always valid UTF-8.
/// - Numbers are written in the shortest form that reads back to the same double
///   (std::to_chars, independent of the locale; negative zero as -0.0, which readers that
///   take -0 for the integer 0 keep negative), integers exactly.
/// - JSON has no NaN or infinity: by construction the writer either refuses them
///   (NonFinite::Throw, the default: kinosteer_analyze never prints a non-finite result) or
///   writes null (NonFinite::Null: summary.json's "no value", e.g. the median time of a
///   planner that never solved).

#include <charconv>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "detail/Parse.h"

namespace kinosteer::detail
{
    /// What JsonWriter::value(double) does with NaN and ±infinity.
    enum class NonFinite
    {
        Throw,  ///< throw std::domain_error
        Null    ///< write null
    };

    /// Appends @p s to @p out as a JSON string literal (with the quotes), escaped as the file
    /// comment says.
    inline void appendJsonString(std::string &out, const std::string &s)
    {
        static const char *const kHex = "0123456789abcdef";
        out += '"';
        const auto *p = reinterpret_cast<const unsigned char *>(s.data());
        const auto *const end = p + s.size();
        while (p != end)
        {
            const unsigned char c = *p;
            if (c < 0x80)
            {
                switch (c)
                {
                    case '"': out += "\\\""; break;
                    case '\\': out += "\\\\"; break;
                    case '\b': out += "\\b"; break;
                    case '\f': out += "\\f"; break;
                    case '\n': out += "\\n"; break;
                    case '\r': out += "\\r"; break;
                    case '\t': out += "\\t"; break;
                    default:
                        if (c < 0x20)
                        {
                            out += "\\u00";
                            out += kHex[c >> 4];
                            out += kHex[c & 0xf];
                        }
                        else
                            out += static_cast<char>(c);
                }
                ++p;
                continue;
            }
            // A multi-byte UTF-8 sequence: its length from the lead byte, then continuation
            // bytes 10xxxxxx; overlong forms, surrogates and code points above U+10FFFF are invalid.
            std::size_t len = 0;
            unsigned int cp = 0;
            if (c >= 0xc2 && c <= 0xdf)
                len = 2, cp = c & 0x1f;
            else if (c >= 0xe0 && c <= 0xef)
                len = 3, cp = c & 0x0f;
            else if (c >= 0xf0 && c <= 0xf4)
                len = 4, cp = c & 0x07;
            bool valid = len != 0 && static_cast<std::size_t>(end - p) >= len;
            for (std::size_t i = 1; valid && i < len; ++i)
            {
                valid = (p[i] & 0xc0) == 0x80;
                cp = (cp << 6) | (p[i] & 0x3f);
            }
            if (valid)
                valid = !(len == 3 && cp < 0x800) && !(len == 4 && (cp < 0x10000 || cp > 0x10ffff)) &&
                        !(cp >= 0xd800 && cp <= 0xdfff);
            if (valid)
            {
                out.append(reinterpret_cast<const char *>(p), len);
                p += len;
            }
            else
            {
                out += "\xef\xbf\xbd";  // U+FFFD for the one bad byte; resynchronise on the next
                ++p;
            }
        }
        out += '"';
    }

    /// @p s as a JSON string literal (with the quotes).
    inline std::string jsonString(const std::string &s)
    {
        std::string out;
        appendJsonString(out, s);
        return out;
    }

    /// Writes one JSON value to a stream; objects and arrays nest with begin/end calls, and
    /// the top-level value ends with a newline. Compact: no blanks between tokens.
    /// Misuse (a value where a key is due, closing what is not open) throws std::logic_error.
    class JsonWriter
    {
    public:
        explicit JsonWriter(std::ostream &out, NonFinite nonFinite = NonFinite::Throw)
          : out_(out), nonFinite_(nonFinite)
        {
        }

        JsonWriter &beginObject() { return open('{', true); }
        JsonWriter &endObject() { return close('}', true); }
        JsonWriter &beginArray() { return open('[', false); }
        JsonWriter &endArray() { return close(']', false); }

        /// The key of the next member of the current object.
        JsonWriter &key(const std::string &k)
        {
            if (stack_.empty() || !stack_.back().object || pendingKey_)
                throw std::logic_error("JSON key '" + k + "' outside an object or after another key");
            comma();
            buf_.clear();
            appendJsonString(buf_, k);
            buf_ += ':';
            out_ << buf_;
            pendingKey_ = true;
            return *this;
        }

        /// A number, in its shortest round-trip form; NaN and ±inf by the NonFinite policy.
        JsonWriter &value(double v)
        {
            if (!std::isfinite(v))
            {
                if (nonFinite_ == NonFinite::Throw)
                    throw std::domain_error("refusing to write the non-finite number " + formatDouble(v) +
                                            " to JSON");
                return null();
            }
            prefix();
            // -0 is an integer literal to most readers (Python's json gives int 0): "-0.0" keeps the sign.
            out_ << (v == 0.0 && std::signbit(v) ? std::string("-0.0") : formatDouble(v));
            return *this;
        }
        JsonWriter &value(float v) { return value(static_cast<double>(v)); }

        /// Any integer type but bool and char, exactly.
        template <class Int, std::enable_if_t<std::is_integral<Int>::value && !std::is_same<Int, bool>::value &&
                                                  !std::is_same<Int, char>::value,
                                              int> = 0>
        JsonWriter &value(Int v)
        {
            prefix();
            char b[24];
            const auto r = std::to_chars(b, b + sizeof b, v);
            out_.write(b, r.ptr - b);
            return *this;
        }
        JsonWriter &value(bool v)
        {
            prefix();
            out_ << (v ? "true" : "false");
            return *this;
        }
        JsonWriter &value(const std::string &v)
        {
            prefix();
            buf_.clear();
            appendJsonString(buf_, v);
            out_ << buf_;
            return *this;
        }
        JsonWriter &value(const char *v) { return value(std::string(v)); }
        JsonWriter &value(const std::vector<double> &v)
        {
            beginArray();
            for (double d : v)
                value(d);
            return endArray();
        }
        JsonWriter &null()
        {
            prefix();
            out_ << "null";
            return *this;
        }

        template <class T>
        JsonWriter &member(const std::string &k, const T &v)
        {
            key(k);
            return value(v);
        }
        /// A member whose value is null.
        JsonWriter &nullMember(const std::string &k)
        {
            key(k);
            return null();
        }

        /// Whether the top-level value is complete.
        bool done() const { return stack_.empty() && written_; }

    private:
        struct Level
        {
            bool object;
            bool first;
        };

        JsonWriter &open(char c, bool object)
        {
            prefix();
            out_ << c;
            stack_.push_back(Level{object, true});
            return *this;
        }
        JsonWriter &close(char c, bool object)
        {
            if (stack_.empty() || stack_.back().object != object || pendingKey_)
                throw std::logic_error(std::string("JSON: unbalanced '") + c + "'");
            out_ << c;
            stack_.pop_back();
            if (stack_.empty())
                out_ << '\n';
            return *this;
        }
        void comma()
        {
            if (!stack_.empty())
            {
                if (!stack_.back().first)
                    out_ << ',';
                stack_.back().first = false;
            }
        }
        /// Before a value: the comma of an array element, or nothing after a key.
        void prefix()
        {
            if (pendingKey_)
                pendingKey_ = false;
            else if (!stack_.empty() && stack_.back().object)
                throw std::logic_error("JSON: a value inside an object needs a key");
            else if (stack_.empty() && written_)
                throw std::logic_error("JSON: a second top-level value");
            else
                comma();
            written_ = true;
        }

        std::ostream &out_;
        NonFinite nonFinite_;
        std::vector<Level> stack_;
        bool pendingKey_{false};
        bool written_{false};
        std::string buf_;
    };
}  // namespace kinosteer::detail
