// Text for messages and reports: numbers in their shortest readable form, "did you mean"
// suggestions and Markdown table headers.
// Every error message of the library and the command line composes its suggestions here.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace auvsim {

/// A number for messages: shortest readable form ("0.005", "-11", "1e+06"), not to_string's
/// six fixed decimals.
std::string number_text(double value);

/// "1 thread", "2 threads": the count and the noun, in the plural unless the count is 1
/// (`plural` where the noun does not take an s).
std::string counted(std::size_t count, std::string_view noun, std::string_view plural = {});

/// The names joined by ", ".
std::string join(const std::vector<std::string>& names);

/// A Markdown table's header: "| a | b |\n|---|---|\n".
std::string markdown_table_header(std::initializer_list<std::string_view> columns);

/// The candidate a misspelt `word` most likely meant, or "" when none is close: the smallest
/// edit distance (insertions, deletions, substitutions, and swaps of two neighbouring letters,
/// each one edit: "tua" is one edit from "tau"), if it is at most a third of the word's
/// letters (at least 1). Case-insensitive.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// "did you mean 'x'?" when a candidate is close, else "valid: a, b, c". With `always_list`
/// the valid names follow the suggestion too (for short lists of values).
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates,
                       bool always_list = false);

}  // namespace auvsim
