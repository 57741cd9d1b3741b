#pragma once
// results.csv read back for the report tests: RFC 4180, strictly, with a test failure for each
// way the text breaks the format.

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shadowlab::compare::testing {

// RFC 4180, strictly: CRLF records, quoted fields with doubled quotes.
inline std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows(1);
    std::string field;
    bool quoted = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            EXPECT_TRUE(field.empty()) << "quote inside an unquoted field at byte " << i;
            quoted = true;
        } else if (c == ',') {
            rows.back().push_back(field);
            field.clear();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            rows.back().push_back(field);
            field.clear();
            rows.emplace_back();
            ++i;
        } else {
            EXPECT_NE(c, '\n') << "bare LF at byte " << i;
            field += c;
        }
    }
    EXPECT_FALSE(quoted) << "unterminated quoted field";
    EXPECT_TRUE(rows.back().empty() && field.empty()) << "the last record must end in CRLF";
    rows.pop_back();
    return rows;
}

}  // namespace shadowlab::compare::testing
