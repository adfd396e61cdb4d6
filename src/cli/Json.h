#pragma once
// A minimal streaming JSON writer for the command-line tools (no dependency).

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::cli
{
    /// Writes one JSON value; objects and arrays nest with begin/end calls.
    /// Non-finite numbers are refused (JSON has none): the tools never print NaN.
    class JsonWriter
    {
    public:
        explicit JsonWriter(std::ostream &out) : out_(out) {}

        JsonWriter &beginObject() { return open('{'); }
        JsonWriter &endObject() { return close('}'); }
        JsonWriter &beginArray() { return open('['); }
        JsonWriter &endArray() { return close(']'); }

        /// The key of the next member of the current object.
        JsonWriter &key(const std::string &k)
        {
            comma();
            string(k);
            out_ << ':';
            pendingKey_ = true;
            return *this;
        }
        JsonWriter &value(double v)
        {
            if (!std::isfinite(v))
                throw std::runtime_error("refusing to write a non-finite number to JSON");
            prefix();
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.17g", v);
            out_ << buf;
            return *this;
        }
        JsonWriter &value(int v)
        {
            prefix();
            out_ << v;
            return *this;
        }
        JsonWriter &value(long v)
        {
            prefix();
            out_ << v;
            return *this;
        }
        JsonWriter &value(unsigned long v)
        {
            prefix();
            out_ << v;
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
            string(v);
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
        template <class T>
        JsonWriter &member(const std::string &k, const T &v)
        {
            key(k);
            return value(v);
        }

    private:
        JsonWriter &open(char c)
        {
            prefix();
            out_ << c;
            first_.push_back(true);
            return *this;
        }
        JsonWriter &close(char c)
        {
            out_ << c;
            first_.pop_back();
            if (first_.empty())
                out_ << '\n';
            return *this;
        }
        void comma()
        {
            if (!first_.empty())
            {
                if (!first_.back())
                    out_ << ',';
                first_.back() = false;
            }
        }
        void prefix()
        {
            if (pendingKey_)
                pendingKey_ = false;
            else
                comma();
        }
        void string(const std::string &s)
        {
            out_ << '"';
            for (char ch : s)
            {
                switch (ch)
                {
                    case '"': out_ << "\\\""; break;
                    case '\\': out_ << "\\\\"; break;
                    case '\n': out_ << "\\n"; break;
                    case '\t': out_ << "\\t"; break;
                    default:
                        if (static_cast<unsigned char>(ch) < 0x20)
                        {
                            char buf[8];
                            std::snprintf(buf, sizeof buf, "\\u%04x", ch);
                            out_ << buf;
                        }
                        else
                            out_ << ch;
                }
            }
            out_ << '"';
        }

        std::ostream &out_;
        std::vector<bool> first_;
        bool pendingKey_{false};
    };
}  // namespace kinosteer::cli
