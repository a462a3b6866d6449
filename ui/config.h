// Reading and writing configurations as TOML: every run writes its resolved configuration next
// to its results, and --config files use the same fields.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <toml++/toml.h>

#include "engine/failures.h"
#include "engine/params.h"

namespace crawlerlab::cli {

// Reads a TOML value as T (bool, an integer type, double or std::string); throws UsageError
// naming `name` ("table.field") when the node holds another type.
template <class T>
T toml_value(const toml::node& n, const std::string& name);

// The [crawler] table of a configuration.
toml::table to_toml(const CrawlerParams& p);
// Overrides the fields present in `t` (a [crawler] table); throws UsageError naming
// `where.field` for unknown fields or wrong types.
void apply_toml(const toml::table& t, CrawlerParams& p, const std::string& where = "crawler");
// Parses a TOML file; throws UsageError with the file and line on syntax errors.
toml::table parse_toml_file(const std::filesystem::path& path, const std::string& option);
// Serialises a table as TOML text.
std::string toml_text(const toml::table& t);
// Throws UsageError naming the option (looked up by field in `options`, else "crawler.FIELD")
// when validate(p) reports a problem.
void require_valid(const CrawlerParams& p, const std::map<std::string, std::string>& options);
// The command-line options that set each CrawlerParams field (--suckers, --dt, ...).
const std::map<std::string, std::string>& crawler_options();

}  // namespace crawlerlab::cli
