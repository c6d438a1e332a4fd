// A small JSON writer for what the monitor sends the page: objects, arrays, numbers (a number
// that is not finite is written null: JSON has no NaN), strings escaped.  Output only; commas are
// placed by the writer.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace windloads::monitor {

class JsonWriter {
public:
    JsonWriter& begin_object() { return open('{'); }
    JsonWriter& end_object() { return close('}'); }
    JsonWriter& begin_array() { return open('['); }
    JsonWriter& end_array() { return close(']'); }
    // The key of the next value in an object.
    JsonWriter& key(const std::string& name) {
        separate();
        write_string(name);
        out_ += ':';
        after_key_ = true;
        return *this;
    }
    // Six significant digits: what a plot of a screen's height resolves, and short.
    JsonWriter& number(double v) {
        separate();
        if (!std::isfinite(v)) {
            out_ += "null";
        } else {
            char text[32];
            std::snprintf(text, sizeof text, "%.6g", v);
            out_ += text;
        }
        return *this;
    }
    JsonWriter& integer(long long v) {
        separate();
        out_ += std::to_string(v);
        return *this;
    }
    JsonWriter& boolean(bool v) {
        separate();
        out_ += v ? "true" : "false";
        return *this;
    }
    JsonWriter& null() {
        separate();
        out_ += "null";
        return *this;
    }
    JsonWriter& string(const std::string& s) {
        separate();
        write_string(s);
        return *this;
    }
    // Already-written JSON as the next value.
    JsonWriter& raw(const std::string& json) {
        separate();
        out_ += json;
        return *this;
    }
    const std::string& str() const { return out_; }
    std::string take() { return std::move(out_); }

private:
    JsonWriter& open(char c) {
        separate();
        out_ += c;
        first_.push_back(true);
        return *this;
    }
    JsonWriter& close(char c) {
        out_ += c;
        first_.pop_back();
        return *this;
    }
    void separate() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (!first_.empty()) {
            if (!first_.back()) out_ += ',';
            first_.back() = false;
        }
    }
    void write_string(const std::string& s) {
        out_ += '"';
        for (const char ch : s) {
            const auto c = static_cast<unsigned char>(ch);
            switch (c) {
                case '"': out_ += "\\\""; break;
                case '\\': out_ += "\\\\"; break;
                case '\n': out_ += "\\n"; break;
                case '\r': out_ += "\\r"; break;
                case '\t': out_ += "\\t"; break;
                default:
                    if (c < 0x20) {
                        char esc[8];
                        std::snprintf(esc, sizeof esc, "\\u%04x", c);
                        out_ += esc;
                    } else {
                        out_ += ch;
                    }
            }
        }
        out_ += '"';
    }
    std::string out_;
    std::vector<bool> first_;
    bool after_key_ = false;
};

}  // namespace windloads::monitor
